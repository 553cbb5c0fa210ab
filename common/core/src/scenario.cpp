// Scenario files: YAML -> Scenario with strict checking, command-line overrides, and the
// scenario back as YAML (architecture.md, "Scenario files").
//
// Every error names where the offending value came from (`file:line`, or the `--set` override
// that supplied it), the dotted key, and what was wrong with it.
#include "grf/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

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

constexpr std::uint64_t kMaxRobots = 100000;
constexpr int kMaxProposals = 100000;
constexpr std::uint64_t kMaxDomain = 232;  // largest DDS domain id with the standard port mapping

// ---------------------------------------------------------------------------------------------
// Number formatting and parsing

std::string formatDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip representation
  return std::string(buf, r.ptr);
}

template <typename T>
std::string formatInt(T v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Strict decimal floating-point (also accepts a leading '+'); the whole text must be consumed.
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

// ---------------------------------------------------------------------------------------------
// Where a value came from

struct Override {
  std::string key;   // dotted key it set
  std::string text;  // the whole "key=value" string
};

struct Ctx {
  std::string origin;
  std::vector<Override> overrides;  // in application order
};

// True if `key` is `prefix` or lies under it ("a.b" is under "a", "a[2]" is under "a").
bool isUnder(const std::string& key, const std::string& prefix) {
  if (key.size() < prefix.size() || key.compare(0, prefix.size(), prefix) != 0) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

std::string location(const Ctx& c, const std::string& key, const YAML::Mark& mark) {
  // The latest override that set this key or a map above it supplied the value.
  for (auto it = c.overrides.rbegin(); it != c.overrides.rend(); ++it) {
    if (!key.empty() && isUnder(key, it->key)) return "--set " + it->text;
  }
  // A key whose content an override changed (or created: such nodes have no position in the
  // file): name the latest override inside it.
  for (auto it = c.overrides.rbegin(); it != c.overrides.rend(); ++it) {
    if (!key.empty() && isUnder(it->key, key)) return "--set " + it->text;
  }
  if (!mark.is_null()) return c.origin + ":" + std::to_string(mark.line + 1);
  return c.origin;
}

[[noreturn]] void fail(const Ctx& c, const std::string& key, const YAML::Mark& mark,
                       const std::string& msg) {
  std::string where = location(c, key, mark);
  throw ScenarioError(where + ": " + (key.empty() ? std::string() : key + ": ") + msg);
}

bool isQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar:
      return isQuoted(n) ? "the string \"" + n.Scalar() + "\"" : "'" + n.Scalar() + "'";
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
// Range checks of numbers

struct Range {
  std::optional<double> lo;
  bool lo_open = false;
  std::optional<double> hi;
  bool hi_open = false;
  std::optional<double> excluded;

  // Empty if `v` is allowed, else what it must be.
  std::string violation(double v) const {
    bool ok = std::isfinite(v);
    if (lo) ok = ok && (lo_open ? v > *lo : v >= *lo);
    if (hi) ok = ok && (hi_open ? v < *hi : v <= *hi);
    if (ok && excluded && v == *excluded) return "must not be " + formatDouble(*excluded);
    if (ok) return {};
    if (lo && hi) {
      return std::string("must be in ") + (lo_open ? "(" : "[") + formatDouble(*lo) + ", " +
             formatDouble(*hi) + (hi_open ? ")" : "]");
    }
    if (lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + formatDouble(*lo);
    if (hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + formatDouble(*hi);
    return "must be a finite number";
  }
};

const Range kAny{};
const Range kPositive{0.0, true, std::nullopt, false, std::nullopt};
const Range kNonNegative{0.0, false, std::nullopt, false, std::nullopt};
const Range kUnit{0.0, false, 1.0, false, std::nullopt};            // [0, 1]
const Range kUnitHalfOpen{0.0, false, 1.0, true, std::nullopt};     // [0, 1)
const Range kUnitPositive{0.0, true, 1.0, false, std::nullopt};     // (0, 1]

template <typename E>
struct EnumName {
  const char* name;
  E value;
};

template <typename E, std::size_t N>
using EnumTable = std::array<EnumName<E>, N>;

constexpr EnumTable<Controller, 3> kControllers{{{"grf", Controller::Grf},
                                                 {"gradient", Controller::Gradient},
                                                 {"global-potential", Controller::GlobalPotential}}};
constexpr EnumTable<Profile, 2> kProfiles{{{"reference", Profile::Reference},
                                           {"paper", Profile::Paper}}};
constexpr EnumTable<SpeedLimit, 2> kSpeedLimits{{{"box", SpeedLimit::Box},
                                                 {"euclidean", SpeedLimit::Euclidean}}};
constexpr EnumTable<TemperatureSchedule, 2> kSchedules{
    {{"constant", TemperatureSchedule::Constant}, {"geometric", TemperatureSchedule::Geometric}}};
constexpr EnumTable<SamplerOutput, 2> kOutputs{{{"mean", SamplerOutput::Mean},
                                                {"sample", SamplerOutput::Sample}}};
constexpr EnumTable<GradientEnergy, 2> kGradientEnergies{{{"potential", GradientEnergy::Potential},
                                                         {"full", GradientEnergy::Full}}};
constexpr EnumTable<NoiseMode, 2> kNoiseModes{{{"per_observation", NoiseMode::PerObservation},
                                               {"per_robot", NoiseMode::PerRobot}}};
constexpr EnumTable<RunMode, 2> kRunModes{{{"lockstep", RunMode::LockStep},
                                           {"realtime", RunMode::RealTime}}};
constexpr EnumTable<NeighbourSource, 2> kSources{{{"sensing", NeighbourSource::Sensing},
                                                  {"peer", NeighbourSource::Peer}}};
const std::vector<std::string> kTransports{std::string(transport::kShm), std::string(transport::kUdp),
                                           std::string(transport::kStar), std::string(transport::kDiscovery),
                                           std::string(transport::kSecure)};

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
// Typed access to one value node

class Value {
 public:
  Value(const Ctx& c, YAML::Node node, std::string key, YAML::Mark mark)
      : c_(c), node_(std::move(node)), key_(std::move(key)), mark_(mark) {}

  const YAML::Node& node() const { return node_; }
  const std::string& key() const { return key_; }
  const YAML::Mark& mark() const { return mark_; }

  [[noreturn]] void error(const std::string& msg) const { fail(c_, key_, mark_, msg); }

  double number(const Range& range) const {
    if (!node_.IsScalar() || isQuoted(node_)) error("expected a number, got " + describe(node_));
    auto v = parseDouble(node_.Scalar());
    if (!v) error("expected a number, got " + describe(node_));
    std::string bad = range.violation(*v);
    if (!bad.empty()) error(bad + ", got " + node_.Scalar());
    return *v;
  }

  std::uint64_t unsignedInt(std::uint64_t lo, std::uint64_t hi) const {
    if (!node_.IsScalar() || isQuoted(node_)) {
      error("expected an integer, got " + describe(node_));
    }
    std::string_view s = node_.Scalar();
    std::string_view digits = s;
    bool negative = false;
    if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) {
      negative = digits.front() == '-';
      digits.remove_prefix(1);
    }
    bool all_digits = !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char ch) {
      return ch >= '0' && ch <= '9';
    });
    if (!all_digits) {
      if (parseDouble(s)) error("must be an integer, got " + std::string(s));
      error("expected an integer, got " + describe(node_));
    }
    std::string range = "must be in [" + formatInt(lo) + ", " + formatInt(hi) + "]";
    if (negative) {
      bool zero = std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
      if (!zero || lo > 0) error(range + ", got " + std::string(s));
      return 0;
    }
    std::uint64_t v = 0;
    auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (r.ec != std::errc() || v < lo || v > hi) error(range + ", got " + std::string(s));
    return v;
  }

  std::string string() const {
    if (!node_.IsScalar()) error("expected a string, got " + describe(node_));
    return node_.Scalar();
  }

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
  const Ctx& c_;
  YAML::Node node_;
  std::string key_;
  YAML::Mark mark_;
};

// ---------------------------------------------------------------------------------------------
// One map of the file: its keys checked against the allowed ones, then typed reads

class Section {
 public:
  // `node` may be null or absent (then the section is empty, every key takes its default).
  Section(const Ctx& c, const YAML::Node& node, std::string path, YAML::Mark mark,
          std::vector<std::string> allowed)
      : c_(c), path_(std::move(path)), mark_(mark) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      fail(c_, path_, mark_, "expected a map of keys, got " + describe(node));
    }
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node k = it->first;  // copies: the iterator yields temporaries
      const YAML::Node v = it->second;
      if (!k.IsScalar()) fail(c_, path_, k.Mark(), "keys must be plain names, got " + describe(k));
      std::string name = k.Scalar();
      std::string full = keyOf(name);
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        fail(c_, full, k.Mark(),
             "unknown key (known keys" + (path_.empty() ? std::string() : " in " + path_) + ": " +
                 joinNames(allowed) + ")");
      }
      if (!seen.insert(name).second) fail(c_, full, k.Mark(), "duplicate key");
      // Scalars: the value's own position; maps, lists and nulls: the key's line.
      YAML::Mark m = v.IsScalar() ? v.Mark() : k.Mark();
      entries_.push_back({name, v, m});
    }
  }

  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  std::string keyOf(const std::string& name) const {
    return path_.empty() ? name : path_ + "." + name;
  }

  bool has(const std::string& name) const { return find(name) != nullptr; }

  std::optional<Value> get(const std::string& name) const {
    const Entry* e = find(name);
    if (!e) return std::nullopt;
    return Value(c_, e->value, keyOf(name), e->mark);
  }

  YAML::Mark markOf(const std::string& name) const {
    const Entry* e = find(name);
    return e ? e->mark : mark_;
  }

  Section section(const std::string& name, std::vector<std::string> allowed) const {
    const Entry* e = find(name);
    return Section(c_, e ? e->value : YAML::Node(), keyOf(name), e ? e->mark : mark_,
                   std::move(allowed));
  }

  void number(const std::string& name, double& out, const Range& range = kAny) const {
    if (auto v = get(name)) out = v->number(range);
  }
  template <typename T>
  void unsignedInt(const std::string& name, T& out, std::uint64_t lo, std::uint64_t hi) const {
    if (auto v = get(name)) out = static_cast<T>(v->unsignedInt(lo, hi));
  }
  template <typename E, std::size_t N>
  void enumeration(const std::string& name, E& out, const EnumTable<E, N>& table) const {
    if (auto v = get(name)) out = v->enumeration(table);
  }

  [[noreturn]] void error(const std::string& name, const std::string& msg) const {
    fail(c_, keyOf(name), markOf(name), msg);
  }

 private:
  struct Entry {
    std::string name;
    YAML::Node value;
    YAML::Mark mark;
  };
  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  const Ctx& c_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------------
// The sections

class Reader {
 public:
  explicit Reader(const Ctx& c) : c_(c) {}

  Scenario read(const YAML::Node& root) {
    Scenario s;
    s.source = c_.origin;
    YAML::Mark top_mark = root.IsDefined() ? root.Mark() : YAML::Mark::null_mark();
    if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
      fail(c_, "", top_mark, "a scenario must be a map of keys, got " + describe(root));
    }
    Section top(c_, root, "", top_mark,
                {"name", "seed", "steps", "controller", "arena", "groups", "model", "sampler",
                 "noise", "init", "metrics", "run", "gradient", "global_potential"});

    if (auto v = top.get("name")) {
      s.name = v->string();
      bool ok = !s.name.empty() && std::all_of(s.name.begin(), s.name.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
               ch == '-' || ch == '_' || ch == '.' || ch == '+';
      });
      if (!ok) {
        v->error("must be a non-empty name of letters, digits, '-', '_', '.', '+', got " +
                 describe(v->node()));
      }
    }
    top.unsignedInt("seed", s.seed, 0, std::numeric_limits<std::uint64_t>::max());
    top.unsignedInt("steps", s.steps, 1, std::numeric_limits<std::uint64_t>::max());
    top.enumeration("controller", s.controller, kControllers);

    readArena(top.section("arena", {"half_width", "obstacles"}), s);
    readGroups(top.section("groups", {"count", "size", "sizes"}), s);
    readModel(top.section("model", {"profile", "dt", "max_speed", "sensing_range", "potential",
                                    "pair_scale", "obstacle_scale", "charge_same",
                                    "charge_other", "charge_obstacle", "obstacle_range",
                                    "obstacle_spacing", "safe_range", "break_energy", "mass",
                                    "consensus_limit", "kinetic_floor", "speed_limit"}),
              s.model);

    {
      Section sec = top.section("sampler", {"proposals", "sigma", "temperature", "schedule",
                                            "cooling_rate", "temperature_min", "burn_in",
                                            "output"});
      auto& p = s.sampler;
      sec.unsignedInt("proposals", p.proposals, 1, kMaxProposals);
      sec.number("sigma", p.sigma, kPositive);
      sec.number("temperature", p.temperature, kPositive);
      sec.enumeration("schedule", p.schedule, kSchedules);
      sec.number("cooling_rate", p.cooling_rate, kUnitPositive);
      sec.number("temperature_min", p.temperature_min, kPositive);
      sec.number("burn_in", p.burn_in, kUnitHalfOpen);
      sec.enumeration("output", p.output, kOutputs);
    }
    {
      Section sec = top.section("noise", {"level", "mode"});
      sec.number("level", s.noise.level, kUnit);
      sec.enumeration("mode", s.noise.mode, kNoiseModes);
    }
    {
      Section sec = top.section("init", {"spread"});
      sec.number("spread", s.init.spread, kUnitPositive);
    }
    {
      Section sec = top.section("metrics", {"cluster_range", "robot_radius"});
      sec.number("cluster_range", s.metrics.cluster_range, kPositive);
      sec.number("robot_radius", s.metrics.robot_radius, kPositive);
    }
    {
      Section sec = top.section("run", {"mode", "rate_hz", "command_timeout_s",
                                        "command_deadline_s", "source", "transport", "domain"});
      auto& r = s.run;
      sec.enumeration("mode", r.mode, kRunModes);
      sec.number("rate_hz", r.rate_hz, kPositive);
      sec.number("command_timeout_s", r.command_timeout_s, kPositive);
      sec.number("command_deadline_s", r.command_deadline_s, kPositive);
      sec.enumeration("source", r.source, kSources);
      const auto source_key = sec.get("source");
      if (auto v = sec.get("transport")) {
        std::string t = v->string();
        if (std::find(kTransports.begin(), kTransports.end(), t) == kTransports.end()) {
          v->error("unknown value '" + t + "' (allowed: " + joinNames(kTransports) + ")");
        }
        r.transport = t;
        if (t == transport::kStar && r.source == NeighbourSource::Peer) {
          v->error("'star' lets agents discover only the world and the monitor, and run.source: peer needs "
                   "agents to reach each other: use udp, shm or discovery");
        }
      } else if (r.transport == transport::kStar && r.source == NeighbourSource::Peer && source_key) {
        source_key->error("peer needs agents to reach each other, and the default run.transport 'star' lets them "
                          "discover only the world and the monitor: set run.transport to udp, shm or discovery");
      }
      sec.unsignedInt("domain", r.domain, 0, kMaxDomain);
    }
    {
      Section sec = top.section("gradient", {"energy", "potential_gain", "step_gain", "difference"});
      sec.enumeration("energy", s.gradient.energy, kGradientEnergies);
      sec.number("potential_gain", s.gradient.potential_gain, kPositive);
      sec.number("step_gain", s.gradient.step_gain, kPositive);
      sec.number("difference", s.gradient.difference, kPositive);
    }
    {
      Section sec = top.section("global_potential",
                                {"same_distance", "other_distance", "gain", "damping"});
      auto& g = s.global_potential;
      sec.number("same_distance", g.same_distance, kPositive);
      sec.number("other_distance", g.other_distance, kPositive);
      sec.number("gain", g.gain, kPositive);
      sec.number("damping", g.damping, kNonNegative);
    }
    return s;
  }

 private:
  Vec2 point(const Value& v) const {
    const YAML::Node& n = v.node();
    if (!n.IsSequence() || n.size() != 2) v.error("expected a point [x, y], got " + describe(n));
    Value x(c_, n[0], v.key() + "[0]", n[0].Mark());
    Value y(c_, n[1], v.key() + "[1]", n[1].Mark());
    return {x.number(kAny), y.number(kAny)};
  }

  void readArena(const Section& sec, Scenario& s) const {
    sec.number("half_width", s.arena_half_width, kPositive);
    const double w = s.arena_half_width;
    const std::string arena = "[-" + formatDouble(w) + ", " + formatDouble(w) +
                              "]^2 (arena.half_width " + formatDouble(w) + ")";
    auto list = sec.get("obstacles");
    if (!list || list->node().IsNull()) return;
    if (!list->node().IsSequence()) list->error("expected a list of obstacles, got " +
                                                describe(list->node()));
    ObstacleSet obstacles;
    const YAML::Node& items = list->node();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const YAML::Node item = items[i];
      const std::string key = list->key() + "[" + std::to_string(i) + "]";
      if (!item.IsMap() || item.size() != 1) {
        fail(c_, key, item.Mark(),
             "expected exactly one of circle: {x, y, radius}, polygon: [[x, y], ...] or "
             "segment: [[x, y], [x, y]], got " + describe(item));
      }
      const YAML::Node kind_node = item.begin()->first;
      const YAML::Node body = item.begin()->second;
      const std::string kind = kind_node.IsScalar() ? kind_node.Scalar() : std::string();
      const std::string bkey = key + "." + kind;
      const YAML::Mark bmark = body.IsScalar() ? body.Mark() : kind_node.Mark();
      if (kind == "circle") {
        Section c(c_, body, bkey, bmark, {"x", "y", "radius"});
        if (!body.IsMap()) fail(c_, bkey, bmark, "expected a map {x, y, radius}, got " +
                                                     describe(body));
        for (const char* req : {"x", "y", "radius"}) {
          if (!c.has(req)) fail(c_, bkey, bmark, std::string("missing key '") + req + "'");
        }
        Circle circle;
        c.number("x", circle.centre.x);
        c.number("y", circle.centre.y);
        c.number("radius", circle.radius, kPositive);
        if (std::abs(circle.centre.x) + circle.radius > w ||
            std::abs(circle.centre.y) + circle.radius > w) {
          fail(c_, bkey, bmark, "the circle must lie inside the arena " + arena);
        }
        obstacles.circles.push_back(circle);
      } else if (kind == "polygon" || kind == "segment") {
        const bool polygon = kind == "polygon";
        if (!body.IsSequence() || (polygon ? body.size() < 3 : body.size() != 2)) {
          fail(c_, bkey, bmark,
               std::string(polygon ? "expected a list of at least 3 points [x, y]"
                                   : "expected a list of 2 points [x, y]") +
                   ", got " + describe(body) +
                   (body.IsSequence() ? " of " + std::to_string(body.size()) : std::string()));
        }
        std::vector<Vec2> pts;
        for (std::size_t j = 0; j < body.size(); ++j) {
          const std::string pkey = bkey + "[" + std::to_string(j) + "]";
          const YAML::Node pn = body[j];
          Vec2 p = point(Value(c_, pn, pkey, pn.Mark()));
          if (std::abs(p.x) > w || std::abs(p.y) > w) {
            fail(c_, pkey, pn.Mark(), "the point must lie inside the arena " + arena);
          }
          pts.push_back(p);
        }
        for (std::size_t j = 0; j < pts.size(); ++j) {
          const std::size_t next = (j + 1) % pts.size();
          if (!polygon && next == 0) break;
          if (pts[j] == pts[next]) {
            const std::size_t at = next == 0 ? j : next;
            const std::string pkey = bkey + "[" + std::to_string(at) + "]";
            fail(c_, pkey, body[at].Mark(),
                 next == 0 ? "the last point repeats the first (a polygon is closed "
                             "automatically)"
                           : "repeats the previous point (zero-length edge)");
          }
        }
        if (polygon) {
          auto edges = polygonEdges(pts);
          obstacles.segments.insert(obstacles.segments.end(), edges.begin(), edges.end());
        } else {
          obstacles.segments.push_back({pts[0], pts[1]});
        }
      } else {
        fail(c_, key + (kind.empty() ? std::string() : "." + kind), kind_node.Mark(),
             "unknown obstacle kind (allowed: circle, polygon, segment)");
      }
    }
    s.obstacles = std::move(obstacles);
  }

  void readGroups(const Section& sec, Scenario& s) const {
    if (sec.has("sizes")) {
      if (sec.has("count") || sec.has("size")) {
        sec.error("sizes", "cannot be combined with groups.count / groups.size");
      }
      auto v = *sec.get("sizes");
      const YAML::Node& n = v.node();
      if (!n.IsSequence() || n.size() == 0) {
        v.error("expected a non-empty list of group sizes, got " + describe(n));
      }
      std::vector<std::uint32_t> sizes;
      std::uint64_t total = 0;
      for (std::size_t i = 0; i < n.size(); ++i) {
        Value item(c_, n[i], v.key() + "[" + std::to_string(i) + "]", n[i].Mark());
        auto size = item.unsignedInt(1, kMaxRobots);
        total += size;
        if (total > kMaxRobots) {
          item.error("the total number of robots must be <= " + formatInt(kMaxRobots));
        }
        sizes.push_back(static_cast<std::uint32_t>(size));
      }
      s.group_sizes = std::move(sizes);
      return;
    }
    std::uint64_t count = s.group_sizes.size();
    std::uint64_t size = s.group_sizes.empty() ? 1 : s.group_sizes.front();
    sec.unsignedInt("count", count, 1, kMaxRobots);
    sec.unsignedInt("size", size, 1, kMaxRobots);
    if (count * size > kMaxRobots) {
      // Blame the key an override set, if one did, else the group size.
      auto overridden = [&](const std::string& k) {
        return std::any_of(c_.overrides.begin(), c_.overrides.end(),
                           [&](const Override& o) { return isUnder(sec.keyOf(k), o.key); });
      };
      std::string which = sec.has("size") ? "size" : "count";
      if (overridden("count") && !overridden("size")) which = "count";
      if (overridden("size")) which = "size";
      sec.error(which, "the total number of robots (" + formatInt(count) + " x " +
                           formatInt(size) + " = " + formatInt(count * size) +
                           ") must be <= " + formatInt(kMaxRobots));
    }
    s.group_sizes.assign(count, static_cast<std::uint32_t>(size));
  }

  static void readModelKeys(const Section& sec, ModelParams& m) {
    sec.number("dt", m.dt, kPositive);
    sec.number("max_speed", m.max_speed, kPositive);
    sec.number("sensing_range", m.sensing_range, kPositive);
    sec.number("pair_scale", m.pair_scale, kPositive);
    sec.number("obstacle_scale", m.obstacle_scale, kPositive);
    sec.number("charge_same", m.charge_same);
    sec.number("charge_other", m.charge_other);
    sec.number("charge_obstacle", m.charge_obstacle);
    sec.number("obstacle_range", m.obstacle_range, kPositive);
    sec.number("obstacle_spacing", m.obstacle_spacing, kPositive);
    sec.number("safe_range", m.safe_range, kNonNegative);
    sec.number("break_energy", m.break_energy);
    sec.number("mass", m.mass, kPositive);
    sec.number("consensus_limit", m.consensus_limit, kPositive);
    sec.number("kinetic_floor", m.kinetic_floor, kNonNegative);
    sec.enumeration("speed_limit", m.speed_limit, kSpeedLimits);
    Section pot = sec.section("potential", {"epsilon", "epsilon0", "r0", "alpha", "distance_floor"});
    auto& p = m.potential;
    pot.number("epsilon", p.epsilon);
    pot.number("epsilon0", p.epsilon0, kPositive);
    pot.number("r0", p.r0, kPositive);
    pot.number("alpha", p.alpha, Range{std::nullopt, false, std::nullopt, false, 6.0});
    pot.number("distance_floor", p.distance_floor, kPositive);
  }

  void readModel(const Section& sec, ModelParams& m) const {
    Profile profile = m.profile;
    sec.enumeration("profile", profile, kProfiles);
    m.profile = profile;
    readModelKeys(sec, m);
    if (profile == Profile::Paper) {
      // The paper's defaults (derived from the explicit sensing range), then the file's keys
      // again so that every explicit value wins over them.
      applyPaperProfile(m);
      readModelKeys(sec, m);
    }
    m.profile = profile;
  }

  const Ctx& c_;
};

// ---------------------------------------------------------------------------------------------
// Overrides: "dotted.key=value" merged into the tree before it is checked

bool validKeyPart(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-';
  });
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

void applyOverride(YAML::Node& root, const std::string& text, Ctx& c) {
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
    throw ScenarioError(c.origin + ": a scenario must be a map of keys, got " + describe(root));
  }

  YAML::Node cur(root);
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (path.empty() ? "" : ".") + parts[i];
    YAML::Node next = cur[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      throw ScenarioError(where + ": " + path + ": is not a map (it is " + describe(next) + ")");
    }
    if (!next.IsDefined() || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[parts[i]]);
    }
    cur.reset(next);
  }
  cur[parts.back()] = value;

  // groups.sizes excludes groups.count / groups.size: an override of one side replaces the
  // other side when that came from the file.
  auto setByOverride = [&](const std::string& k) {
    return std::any_of(c.overrides.begin(), c.overrides.end(),
                       [&](const Override& o) { return isUnder(k, o.key); });
  };
  if (parts.size() == 2 && parts[0] == "groups") {
    std::vector<std::string> other;
    if (parts[1] == "sizes") other = {"count", "size"};
    if (parts[1] == "count" || parts[1] == "size") other = {"sizes"};
    for (const auto& o : other) {
      if (cur[o].IsDefined() && !setByOverride("groups." + o)) cur.remove(o);
    }
  }
  c.overrides.push_back({key, text});
}

// ---------------------------------------------------------------------------------------------
// Writing

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string point(Vec2 p) { return "[" + formatDouble(p.x) + ", " + formatDouble(p.y) + "]"; }

bool sameSegments(const std::vector<Segment>& a, const std::vector<Segment>& b, std::size_t at) {
  if (at + a.size() > b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i].a == b[at + i].a) || !(a[i].b == b[at + i].b)) return false;
  }
  return true;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
  Ctx c;
  c.origin = origin;
  YAML::Node root;
  try {
    std::vector<YAML::Node> docs = YAML::LoadAll(yaml_text);
    if (docs.size() > 1) {
      throw ScenarioError(origin + ":" + std::to_string(docs[1].Mark().line + 1) +
                          ": a scenario file holds one YAML document, this is the second");
    }
    if (!docs.empty()) root = docs[0];
  } catch (const YAML::Exception& e) {
    std::string line = e.mark.is_null() ? std::string() : ":" + std::to_string(e.mark.line + 1);
    throw ScenarioError(origin + line + ": invalid YAML: " + e.msg);
  }
  try {
    for (const auto& o : overrides) applyOverride(root, o, c);
    return Reader(c).read(root);
  } catch (const YAML::Exception& e) {
    // Not expected (every access is checked first); keep the origin in the message anyway.
    std::string line = e.mark.is_null() ? std::string() : ":" + std::to_string(e.mark.line + 1);
    throw ScenarioError(origin + line + ": " + e.msg);
  }
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ScenarioError(path + ": scenario file not found");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(path + ": is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read scenario file");
  return parseScenario(text.str(), path, overrides);
}

const char* controllerName(Controller c) { return enumName(kControllers, c); }
std::vector<std::string> controllerNames() { return enumNames(kControllers); }

std::string scenarioToYaml(const Scenario& s) {
  std::ostringstream o;
  auto d = [](double v) { return formatDouble(v); };
  o << "# Scenario '" << s.name << "' with every key at its effective value.\n";
  if (!s.source.empty()) o << "# source: " << s.source << "\n";
  o << "name: " << quoted(s.name) << "\n";
  o << "seed: " << formatInt(s.seed) << "\n";
  o << "steps: " << formatInt(s.steps) << "\n";
  o << "controller: " << enumName(kControllers, s.controller) << "\n";

  o << "arena:\n";
  o << "  half_width: " << d(s.arena_half_width) << "\n";
  {
    // Segments go back as the polygons they came from where polygonEdges() reproduces them
    // exactly, else one by one; segments first, then circles, so parsing restores both lists.
    std::vector<std::string> items;
    const auto& segs = s.obstacles.segments;
    std::size_t i = 0;
    while (i < segs.size()) {
      std::size_t used = 0;
      std::vector<Vec2> verts{segs[i].a};
      for (std::size_t j = i; j < segs.size(); ++j) {
        if (j > i && !(segs[j].a == segs[j - 1].b)) break;
        if (j >= i + 2 && segs[j].b == segs[i].a) {
          if (sameSegments(polygonEdges(verts), segs, i)) used = j - i + 1;
          break;
        }
        verts.push_back(segs[j].b);
      }
      if (used > 0) {
        std::string item = "polygon: [";
        for (std::size_t k = 0; k < verts.size(); ++k) item += (k ? ", " : "") + point(verts[k]);
        items.push_back(item + "]");
        i += used;
      } else {
        items.push_back("segment: [" + point(segs[i].a) + ", " + point(segs[i].b) + "]");
        ++i;
      }
    }
    for (const auto& c : s.obstacles.circles) {
      items.push_back("circle: {x: " + d(c.centre.x) + ", y: " + d(c.centre.y) +
                      ", radius: " + d(c.radius) + "}");
    }
    if (items.empty()) {
      o << "  obstacles: []\n";
    } else {
      o << "  obstacles:\n";
      for (const auto& item : items) o << "    - " << item << "\n";
    }
  }

  o << "groups:\n";
  const auto& g = s.group_sizes;
  if (!g.empty() && std::all_of(g.begin(), g.end(), [&](std::uint32_t v) { return v == g[0]; })) {
    o << "  count: " << g.size() << "\n";
    o << "  size: " << g[0] << "\n";
  } else {
    o << "  sizes: [";
    for (std::size_t i = 0; i < g.size(); ++i) o << (i ? ", " : "") << g[i];
    o << "]\n";
  }

  const auto& m = s.model;
  o << "model:\n";
  o << "  profile: " << enumName(kProfiles, m.profile) << "\n";
  o << "  dt: " << d(m.dt) << "\n";
  o << "  max_speed: " << d(m.max_speed) << "\n";
  o << "  sensing_range: " << d(m.sensing_range) << "\n";
  o << "  potential:\n";
  o << "    epsilon: " << d(m.potential.epsilon) << "\n";
  o << "    epsilon0: " << d(m.potential.epsilon0) << "\n";
  o << "    r0: " << d(m.potential.r0) << "\n";
  o << "    alpha: " << d(m.potential.alpha) << "\n";
  o << "    distance_floor: " << d(m.potential.distance_floor) << "\n";
  o << "  pair_scale: " << d(m.pair_scale) << "\n";
  o << "  obstacle_scale: " << d(m.obstacle_scale) << "\n";
  o << "  charge_same: " << d(m.charge_same) << "\n";
  o << "  charge_other: " << d(m.charge_other) << "\n";
  o << "  charge_obstacle: " << d(m.charge_obstacle) << "\n";
  o << "  obstacle_range: " << d(m.obstacle_range) << "\n";
  o << "  obstacle_spacing: " << d(m.obstacle_spacing) << "\n";
  o << "  safe_range: " << d(m.safe_range) << "\n";
  o << "  break_energy: " << d(m.break_energy) << "\n";
  o << "  mass: " << d(m.mass) << "\n";
  o << "  consensus_limit: " << d(m.consensus_limit) << "\n";
  o << "  kinetic_floor: " << d(m.kinetic_floor) << "\n";
  o << "  speed_limit: " << enumName(kSpeedLimits, m.speed_limit) << "\n";

  const auto& sp = s.sampler;
  o << "sampler:\n";
  o << "  proposals: " << sp.proposals << "\n";
  o << "  sigma: " << d(sp.sigma) << "\n";
  o << "  temperature: " << d(sp.temperature) << "\n";
  o << "  schedule: " << enumName(kSchedules, sp.schedule) << "\n";
  o << "  cooling_rate: " << d(sp.cooling_rate) << "\n";
  o << "  temperature_min: " << d(sp.temperature_min) << "\n";
  o << "  burn_in: " << d(sp.burn_in) << "\n";
  o << "  output: " << enumName(kOutputs, sp.output) << "\n";

  o << "noise:\n";
  o << "  level: " << d(s.noise.level) << "\n";
  o << "  mode: " << enumName(kNoiseModes, s.noise.mode) << "\n";
  o << "init:\n";
  o << "  spread: " << d(s.init.spread) << "\n";
  o << "metrics:\n";
  o << "  cluster_range: " << d(s.metrics.cluster_range) << "\n";
  o << "  robot_radius: " << d(s.metrics.robot_radius) << "\n";

  const auto& r = s.run;
  o << "run:\n";
  o << "  mode: " << enumName(kRunModes, r.mode) << "\n";
  o << "  rate_hz: " << d(r.rate_hz) << "\n";
  o << "  command_timeout_s: " << d(r.command_timeout_s) << "\n";
  o << "  command_deadline_s: " << d(r.command_deadline_s) << "\n";
  o << "  source: " << enumName(kSources, r.source) << "\n";
  o << "  transport: " << quoted(r.transport) << "\n";
  o << "  domain: " << r.domain << "\n";

  o << "gradient:\n";
  o << "  energy: " << enumName(kGradientEnergies, s.gradient.energy) << "\n";
  o << "  potential_gain: " << d(s.gradient.potential_gain) << "\n";
  o << "  step_gain: " << d(s.gradient.step_gain) << "\n";
  o << "  difference: " << d(s.gradient.difference) << "\n";
  const auto& gp = s.global_potential;
  o << "global_potential:\n";
  o << "  same_distance: " << d(gp.same_distance) << "\n";
  o << "  other_distance: " << d(gp.other_distance) << "\n";
  o << "  gain: " << d(gp.gain) << "\n";
  o << "  damping: " << d(gp.damping) << "\n";
  return o.str();
}

const char* runModeName(RunMode m) { return enumName(kRunModes, m); }
const char* neighbourSourceName(NeighbourSource s) { return enumName(kSources, s); }
std::vector<std::string> runModeNames() { return enumNames(kRunModes); }
std::vector<std::string> neighbourSourceNames() { return enumNames(kSources); }
std::vector<std::string> transportNames() { return kTransports; }
const char* runModeLabel(RunMode m) { return m == RunMode::LockStep ? "lock-step" : "real-time"; }

bool neighbourSourceFromName(const std::string& name, NeighbourSource& out) {
  for (const auto& e : kSources) {
    if (name == e.name) {
      out = e.value;
      return true;
    }
  }
  return false;
}

}  // namespace grf
