#include "scenario_overrides.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "scenario_schema.hpp"

namespace grf {
namespace {

bool validKeyPart(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
  });
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

// The keys that cannot be combined with `path` (schema::Key::excludes, either way round).
std::vector<std::string> exclusiveWith(const std::string& path) {
  std::vector<std::string> out;
  for (const schema::Key& k : schema::keys()) {
    if (k.path == path) out.insert(out.end(), k.excludes.begin(), k.excludes.end());
    if (std::find(k.excludes.begin(), k.excludes.end(), path) != k.excludes.end()) {
      out.push_back(k.path);
    }
  }
  return out;
}

}  // namespace

void applyOverride(YAML::Node& root, const std::string& text, yaml::Source& src) {
  const std::string where = "--set " + text;
  auto eq = text.find('=');
  if (eq == std::string::npos) {
    throw ScenarioError(where + ": expected dotted.key=value (e.g. model.sensing_range=0.3)");
  }
  const std::string key = trim(text.substr(0, eq));
  const std::string value_text = text.substr(eq + 1);
  std::vector<std::string> parts;
  {
    std::string part;
    std::istringstream in(key);
    while (std::getline(in, part, '.')) parts.push_back(part);
    if (!key.empty() && key.back() == '.') parts.emplace_back();
  }
  if (parts.empty() || !std::all_of(parts.begin(), parts.end(), validKeyPart)) {
    throw ScenarioError(where + ": invalid key '" + key + "' (expected names joined by '.')");
  }
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where + ": invalid YAML value: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ScenarioError(src.origin + ": a scenario must be a map of keys, got " + yaml::describe(root));
  }

  YAML::Node cur(root);
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (path.empty() ? "" : ".") + parts[i];
    YAML::Node next = cur[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      std::string what = where;
      what += ": " + path + ": is not a map (it is " + yaml::describe(next) + ")";
      throw ScenarioError(what);
    }
    if (!next.IsDefined() || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[parts[i]]);
    }
    cur.reset(next);
  }
  cur[parts.back()] = value;

  // An override of one side of an exclusive pair (groups.sizes vs groups.count / groups.size)
  // replaces the other side when that came from the file.
  auto setByOverride = [&](const std::string& k) {
    return std::any_of(src.overrides.begin(), src.overrides.end(),
                       [&](const yaml::Override& o) { return yaml::isUnder(k, o.key); });
  };
  for (const std::string& other : exclusiveWith(key)) {
    const std::string leaf = other.substr(other.rfind('.') + 1);  // same section as `key`
    if (cur[leaf].IsDefined() && !setByOverride(other)) cur.remove(leaf);
  }
  src.overrides.push_back({key, text});
}

}  // namespace grf
