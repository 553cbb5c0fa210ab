#include "grf/yaml_read.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>

#include "grf/yaml_text.hpp"

namespace grf::yaml {

// ---------------------------------------------------------------------------------------------
// Where a value came from

bool isUnder(const std::string& key, const std::string& prefix) {
  if (key.size() < prefix.size() || key.compare(0, prefix.size(), prefix) != 0) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

std::string location(const Source& src, const std::string& key, const YAML::Mark& mark) {
  // The latest override that set this key or a map above it supplied the value.
  for (auto it = src.overrides.rbegin(); it != src.overrides.rend(); ++it) {
    if (!key.empty() && isUnder(key, it->key)) return "--set " + it->text;
  }
  // A key whose content an override changed (or created: such nodes have no position in the
  // file): name the latest override inside it.
  for (auto it = src.overrides.rbegin(); it != src.overrides.rend(); ++it) {
    if (!key.empty() && isUnder(it->key, key)) return "--set " + it->text;
  }
  if (!mark.is_null()) return src.origin + ":" + std::to_string(mark.line + 1);
  return src.origin;
}

void fail(const Source& src, const std::string& key, const YAML::Mark& mark, const std::string& msg) {
  std::string where = location(src, key, mark);
  throw ScenarioError(where + ": " + (key.empty() ? std::string() : key + ": ") + msg);
}

// ---------------------------------------------------------------------------------------------
// Describing what was found

bool isQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return isQuoted(n) ? "the string \"" + n.Scalar() + "\"" : "'" + n.Scalar() + "'";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Parsing scalars

std::optional<double> parseDouble(std::string_view s) {
  // YAML's spellings of infinity and not-a-number (rejected later as not finite).
  for (std::string_view inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (s == inf) return std::numeric_limits<double>::infinity();
  }
  for (std::string_view inf : {"-.inf", "-.Inf", "-.INF"}) {
    if (s == inf) return -std::numeric_limits<double>::infinity();
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  double v = 0.0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parseDigits(std::string_view s) {
  const auto digit = [](char ch) { return ch >= '0' && ch <= '9'; };
  if (s.empty() || !std::all_of(s.begin(), s.end(), digit)) return std::nullopt;
  std::uint64_t v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc()) return std::nullopt;  // beyond 2^64 - 1
  return v;
}

std::string Range::violation(double v) const {
  bool ok = std::isfinite(v);
  if (lo) ok = ok && (lo_open ? v > *lo : v >= *lo);
  if (hi) ok = ok && (hi_open ? v < *hi : v <= *hi);
  if (ok && excluded && v == *excluded) return "must not be " + formatDouble(*excluded);
  if (ok) return {};
  if (lo && hi) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + formatDouble(*lo) + ", " + formatDouble(*hi) +
           (hi_open ? ")" : "]");
  }
  if (lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + formatDouble(*lo);
  if (hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + formatDouble(*hi);
  return "must be a finite number";
}

// ---------------------------------------------------------------------------------------------
// Value

double Value::number(const Range& range) const {
  if (!node_.IsScalar() || isQuoted(node_)) error("expected a number, got " + describe(node_));
  auto v = parseDouble(node_.Scalar());
  if (!v) error("expected a number, got " + describe(node_));
  std::string bad = range.violation(*v);
  if (!bad.empty()) error(bad + ", got " + node_.Scalar());
  return *v;
}

std::uint64_t Value::unsignedInt(std::uint64_t lo, std::uint64_t hi) const {
  if (!node_.IsScalar() || isQuoted(node_)) error("expected an integer, got " + describe(node_));
  std::string_view s = node_.Scalar();
  std::string_view digits = s;
  bool negative = false;
  if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) {
    negative = digits.front() == '-';
    digits.remove_prefix(1);
  }
  bool all_digits =
      !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (!all_digits) {
    // A number, just not an integer, gets the sharper message.
    if (parseDouble(s)) error("must be an integer, got " + std::string(s));
    error("expected an integer, got " + describe(node_));
  }
  std::string range = "must be in [" + formatInt(lo) + ", " + formatInt(hi) + "]";
  if (negative) {
    // Never wrapped around: only -0 can be allowed.
    bool zero = std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
    if (!zero || lo > 0) error(range + ", got " + std::string(s));
    return 0;
  }
  auto v = parseDigits(digits);
  if (!v || *v < lo || *v > hi) error(range + ", got " + std::string(s));
  return *v;
}

std::string Value::string(const std::string& what) const {
  if (!node_.IsScalar()) error("expected " + what + ", got " + describe(node_));
  return node_.Scalar();
}

bool Value::boolean() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v)) {
    error("expected true or false, got " + describe(node_));
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// Section

Section::Section(const Source& src, const YAML::Node& node, std::string path, YAML::Mark mark,
                 std::vector<std::string> allowed)
    : src_(&src), path_(std::move(path)), mark_(mark) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap()) fail(src, path_, mark_, "expected a map of keys, got " + describe(node));
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // copies: the iterator yields temporaries
    const YAML::Node v = it->second;
    if (!k.IsScalar()) fail(src, path_, k.Mark(), "keys must be plain names, got " + describe(k));
    const std::string& name = k.Scalar();
    std::string full = keyOf(name);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      fail(src, full, k.Mark(),
           "unknown key (known keys" + (path_.empty() ? std::string() : " in " + path_) + ": " + joinNames(allowed) +
               ")");
    }
    if (!seen.insert(name).second) fail(src, full, k.Mark(), "duplicate key");
    YAML::Mark m = v.IsScalar() ? v.Mark() : k.Mark();
    entries_.push_back({name, v, m});
  }
}

std::string Section::keyOf(const std::string& name) const { return path_.empty() ? name : path_ + "." + name; }

std::optional<Value> Section::get(const std::string& name) const {
  const Entry* e = find(name);
  if (!e) return std::nullopt;
  return Value(*src_, e->value, keyOf(name), e->mark);
}

YAML::Mark Section::markOf(const std::string& name) const {
  const Entry* e = find(name);
  return e ? e->mark : mark_;
}

Section Section::section(const std::string& name, std::vector<std::string> allowed) const {
  const Entry* e = find(name);
  return Section(*src_, e ? e->value : YAML::Node(), keyOf(name), e ? e->mark : mark_, std::move(allowed));
}

const Section::Entry* Section::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Files

namespace {

std::string withArticle(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

std::string lineOf(const YAML::Mark& mark) {
  return mark.is_null() ? std::string() : ":" + std::to_string(mark.line + 1);
}

// Where each document starts; nothing is built.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// yaml-cpp 0.7's LoadAll() never returns on some invalid input, e.g. a lone ',' (yaml-cpp issue
// 1040, found by fuzz/fuzz_scenario): its parser hands out the same null document again and again
// without consuming the token, and LoadAll() collects them until memory runs out. The documents
// are parsed here first, without building them: one that starts where the one before it started
// is that loop. Parse errors are the ones LoadAll() would throw (the same parser).
void checkDocumentsEnd(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts docs;
  while (parser.HandleNextDocument(docs)) {
    const auto n = docs.starts.size();
    if (n >= 2 && docs.starts[n - 1].pos == docs.starts[n - 2].pos) {
      throw ScenarioError(origin + lineOf(docs.starts[n - 1]) +
                          ": invalid YAML: no value can start here (a ',' outside [...] or {...}?)");
    }
  }
}

}  // namespace

YAML::Node loadDocument(const std::string& text, const std::string& origin, const std::string& kind) {
  try {
    checkDocumentsEnd(text, origin);
    std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1) {
      throw ScenarioError(origin + lineOf(docs[1].Mark()) + ": " + withArticle(kind) +
                          " holds one YAML document, this is the second");
    }
    return docs.empty() ? YAML::Node() : docs[0];
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + lineOf(e.mark) + ": invalid YAML: " + e.msg);
  }
}

std::string readTextFile(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ScenarioError(path + ": " + kind + " not found");
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(path + ": is a directory, not " + withArticle(kind));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open " + kind);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read " + kind);
  return text.str();
}

}  // namespace grf::yaml
