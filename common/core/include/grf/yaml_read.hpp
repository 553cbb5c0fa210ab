// Typed, checked reads of the project's YAML files (scenarios, experiments).
//
// Every error is a ScenarioError "where: key: what": `where` is `file:line`, or the `--set`
// override that supplied the value; `key` is the dotted key; `what` says what was wrong and
// what was found instead.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grf/scenario_error.hpp"

namespace grf::yaml {

// ---------------------------------------------------------------------------------------------
// Where a value came from

// One "dotted.key=value" override as applied.
struct Override {
  std::string key;   // dotted key it set
  std::string text;  // the whole "key=value" string
};

// A file and the overrides applied on top of it (in application order).
struct Source {
  std::string origin;
  std::vector<Override> overrides;
};

// True if `key` is `prefix` or lies under it ("a.b" is under "a", "a[2]" is under "a").
bool isUnder(const std::string& key, const std::string& prefix);

// "--set key=value" when an override supplied or changed `key`, else "origin:line" (or
// "origin" when the mark is null).
std::string location(const Source& src, const std::string& key, const YAML::Mark& mark);

[[noreturn]] void fail(const Source& src, const std::string& key, const YAML::Mark& mark, const std::string& msg);

// ---------------------------------------------------------------------------------------------
// Describing what was found

bool isQuoted(const YAML::Node& n);
// "null", "a list", "a map", "'text'" or "the string \"text\"".
std::string describe(const YAML::Node& n);
std::string joinNames(const std::vector<std::string>& names);

// ---------------------------------------------------------------------------------------------
// Parsing scalars

// Strict decimal floating point (a leading '+' allowed, the whole text consumed); YAML's
// .inf/.nan spellings too (a Range rejects them as not finite).
std::optional<double> parseDouble(std::string_view s);
// Decimal digits only (no sign); nullopt when empty, not all digits, or beyond 2^64 - 1.
std::optional<std::uint64_t> parseDigits(std::string_view s);

// The numbers a key allows; every bound optional, open or closed, and one excluded value.
struct Range {
  std::optional<double> lo;
  bool lo_open = false;
  std::optional<double> hi;
  bool hi_open = false;
  std::optional<double> excluded;

  // Empty if `v` is allowed, else what it must be.
  std::string violation(double v) const;
};

inline const Range kAny{};
inline const Range kPositive{0.0, true, std::nullopt, false, std::nullopt};
inline const Range kNonNegative{0.0, false, std::nullopt, false, std::nullopt};
inline const Range kUnit{0.0, false, 1.0, false, std::nullopt};         // [0, 1]
inline const Range kUnitHalfOpen{0.0, false, 1.0, true, std::nullopt};  // [0, 1)
inline const Range kUnitPositive{0.0, true, 1.0, false, std::nullopt};  // (0, 1]
inline const Range kUnitOpen{0.0, true, 1.0, true, std::nullopt};       // (0, 1)

// The file's names of an enum's values; the first is the fallback when writing.
template <typename E>
struct EnumName {
  const char* name;
  E value;
};

template <typename E, std::size_t N>
using EnumTable = std::array<EnumName<E>, N>;

template <typename E, std::size_t N>
const char* enumName(const EnumTable<E, N>& table, E v) {
  for (const auto& e : table) {
    if (e.value == v) return e.name;
  }
  return table[0].name;
}

template <typename E, std::size_t N>
std::vector<std::string> enumNames(const EnumTable<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.name);
  return out;
}

// ---------------------------------------------------------------------------------------------
// One value node, with the key and position its errors name

class Value {
 public:
  Value(const Source& src, const YAML::Node& node, std::string key, YAML::Mark mark)
      : src_(&src), node_(node), key_(std::move(key)), mark_(mark) {}

  const YAML::Node& node() const { return node_; }
  const std::string& key() const { return key_; }
  const YAML::Mark& mark() const { return mark_; }
  const Source& source() const { return *src_; }

  [[noreturn]] void error(const std::string& msg) const { fail(*src_, key_, mark_, msg); }

  // An unquoted number within `range`.
  double number(const Range& range) const;
  // An unquoted decimal integer in [lo, hi] (a leading '+' allowed; "-0" only if lo is 0).
  std::uint64_t unsignedInt(std::uint64_t lo, std::uint64_t hi) const;
  // Any scalar; `what` names what was expected in the error ("a string", "a path", ...).
  std::string string(const std::string& what = "a string") const;
  // YAML's true/false spellings (true, yes, on, y, ... in lower, upper or title case).
  bool boolean() const;

  template <typename E, std::size_t N>
  E enumeration(const EnumTable<E, N>& table) const {
    std::string allowed = joinNames(enumNames(table));
    if (!node_.IsScalar()) error("expected one of " + allowed + ", got " + describe(node_));
    for (const auto& e : table) {
      if (node_.Scalar() == e.name) return e.value;
    }
    error("unknown value '" + node_.Scalar() + "' (allowed: " + allowed + ")");
  }

 private:
  const Source* src_;
  YAML::Node node_;
  std::string key_;
  YAML::Mark mark_;
};

// ---------------------------------------------------------------------------------------------
// One map: its keys checked against the allowed ones when constructed, then typed reads

class Section {
 public:
  // `node` may be null or absent (then the section is empty, every key takes its default).
  // Errors: not a map, a key that is not a plain name, an unknown or a duplicate key.
  Section(const Source& src, const YAML::Node& node, std::string path, YAML::Mark mark,
          std::vector<std::string> allowed);

  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const Source& source() const { return *src_; }
  std::string keyOf(const std::string& name) const;

  bool has(const std::string& name) const { return find(name) != nullptr; }
  // Scalars carry their own position; maps, lists and nulls the line of their key.
  std::optional<Value> get(const std::string& name) const;
  YAML::Mark markOf(const std::string& name) const;
  Section section(const std::string& name, std::vector<std::string> allowed) const;

  [[noreturn]] void error(const std::string& name, const std::string& msg) const {
    fail(*src_, keyOf(name), markOf(name), msg);
  }

 private:
  struct Entry {
    std::string name;
    YAML::Node value;
    YAML::Mark mark;
  };
  const Entry* find(const std::string& name) const;

  const Source* src_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------------
// Files

// `kind` names the file in errors: "scenario file", "experiment file".

// The one document of `text` (a null node when there is none). Errors: invalid YAML
// (at its line), a second document.
YAML::Node loadDocument(const std::string& text, const std::string& origin, const std::string& kind);

// The whole file. Errors: "x.yaml: scenario file not found", "x.yaml: is a directory, not a
// scenario file", cannot open, cannot read.
std::string readTextFile(const std::string& path, const std::string& kind);

}  // namespace grf::yaml
