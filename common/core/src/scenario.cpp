// Scenario files: YAML -> Scenario with strict checking, command-line overrides, and the
// scenario back as YAML (architecture.md, "Scenario files"). The keys themselves are one table
// (scenario_schema.cpp); this file walks it.
//
// Every error names where the offending value came from (`file:line`, or the `--set` override
// that supplied it), the dotted key, and what was wrong with it.
#include "grf/scenario.hpp"

#include <sstream>

#include "grf/yaml_read.hpp"
#include "scenario_overrides.hpp"
#include "scenario_schema.hpp"

namespace grf {

void applyPaperProfile(ModelParams& m) {
  m.profile = Profile::Paper;
  m.pair_scale = 1.0;
  m.obstacle_scale = 1.0;
  m.obstacle_range = m.sensing_range;
  m.speed_limit = SpeedLimit::Euclidean;
}

std::uint32_t Scenario::robotCount() const {
  std::uint64_t n = 0;
  for (std::uint32_t g : group_sizes) n += g;
  return static_cast<std::uint32_t>(n);
}

std::vector<std::uint32_t> Scenario::groupOfRobots() const {
  std::vector<std::uint32_t> out;
  out.reserve(robotCount());
  for (std::size_t g = 0; g < group_sizes.size(); ++g) {
    out.insert(out.end(), group_sizes[g], static_cast<std::uint32_t>(g));
  }
  return out;
}

ObstacleSet Scenario::worldObstacles() const {
  ObstacleSet w;
  w.segments = arenaWalls(arena_half_width);
  w.segments.insert(w.segments.end(), obstacles.segments.begin(), obstacles.segments.end());
  w.circles = obstacles.circles;
  return w;
}

namespace {

const std::string kFileKind = "scenario file";

// Two keys of `sec` that exclude each other: an error at the one that names the other.
void checkExclusive(const yaml::Section& sec, const schema::Section& spec) {
  for (const auto& e : spec.entries) {
    if (!e.key || e.key->excludes.empty() || !sec.has(e.name)) continue;
    std::string names;
    bool clash = false;
    for (const std::string& other : e.key->excludes) {
      names += (names.empty() ? "" : " / ") + other;
      clash = clash || sec.has(other.substr(other.rfind('.') + 1));
    }
    if (clash) sec.error(e.name, "cannot be combined with " + names);
  }
}

// Reads the map `sec` by `spec` (its keys already checked): its own keys in table order, then
// its subsections, each with the section's rule where it has one.
void readSection(const yaml::Section& sec, const schema::Section& spec, Scenario& s) {
  checkExclusive(sec, spec);
  const auto read_keys = [&] {
    for (const auto& e : spec.entries) {
      if (!e.key) continue;
      if (auto v = sec.get(e.name)) e.key->read(*v, sec, s);
    }
    for (const auto& e : spec.entries) {
      if (e.section) readSection(sec.section(e.name, e.section->names()), *e.section, s);
    }
  };
  if (spec.read) {
    spec.read(sec, s, read_keys);
  } else {
    read_keys();
  }
}

Scenario readScenario(const YAML::Node& root, const yaml::Source& src) {
  Scenario s;
  s.source = src.origin;
  YAML::Mark top_mark = root.IsDefined() ? root.Mark() : YAML::Mark::null_mark();
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    yaml::fail(src, "", top_mark, "a scenario must be a map of keys, got " + yaml::describe(root));
  }
  const schema::Section& spec = schema::root();
  readSection(yaml::Section(src, root, "", top_mark, spec.names()), spec, s);
  return s;
}

// Writes `spec`'s keys and subsections in table order, `indent` deep.
void writeSection(std::ostringstream& o, const schema::Section& spec, const Scenario& s, const std::string& indent) {
  for (const auto& e : spec.entries) {
    if (e.section) {
      o << indent << e.name << ":\n";
      writeSection(o, *e.section, s, indent + "  ");
    } else if (e.key->write_items) {
      const std::vector<std::string> items = e.key->write_items(s);
      if (items.empty()) {
        o << indent << e.name << ": []\n";
      } else {
        o << indent << e.name << ":\n";
        for (const auto& item : items) o << indent << "  - " << item << "\n";
      }
    } else if (auto text = e.key->write(s)) {
      o << indent << e.name << ": " << *text << "\n";
    }
  }
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
  yaml::Source src{origin, {}};
  YAML::Node root = yaml::loadDocument(yaml_text, origin, kFileKind);
  try {
    for (const auto& o : overrides) applyOverride(root, o, src);
    return readScenario(root, src);
  } catch (const YAML::Exception& e) {
    // Not expected (every access is checked first); keep the origin in the message anyway.
    std::string line = e.mark.is_null() ? std::string() : ":" + std::to_string(e.mark.line + 1);
    throw ScenarioError(origin + line + ": " + e.msg);
  }
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  return parseScenario(yaml::readTextFile(path, kFileKind), path, overrides);
}

std::string scenarioToYaml(const Scenario& s) {
  std::ostringstream o;
  o << "# Scenario '" << s.name << "' with every key at its effective value.\n";
  if (!s.source.empty()) o << "# source: " << s.source << "\n";
  writeSection(o, schema::root(), s, "");
  return o.str();
}

std::vector<std::string> scenarioKeys() {
  std::vector<std::string> out;
  for (const auto& k : schema::keys()) out.push_back(k.path);
  return out;
}

const char* controllerName(Controller c) { return yaml::enumName(schema::kControllers, c); }
std::vector<std::string> controllerNames() { return yaml::enumNames(schema::kControllers); }
const char* runModeName(RunMode m) { return yaml::enumName(schema::kRunModes, m); }
const char* neighbourSourceName(NeighbourSource s) { return yaml::enumName(schema::kSources, s); }
std::vector<std::string> runModeNames() { return yaml::enumNames(schema::kRunModes); }
std::vector<std::string> neighbourSourceNames() { return yaml::enumNames(schema::kSources); }
std::vector<std::string> transportNames() { return schema::kTransports; }
const char* runModeLabel(RunMode m) {
  if (m == RunMode::Bridge) return "real-time bridge";
  return m == RunMode::LockStep ? "lock-step" : "real-time";
}

bool neighbourSourceFromName(const std::string& name, NeighbourSource& out) {
  for (const auto& e : schema::kSources) {
    if (name == e.name) {
      out = e.value;
      return true;
    }
  }
  return false;
}

}  // namespace grf
