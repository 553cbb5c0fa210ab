#include "scenario_schema.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <type_traits>

#include "grf/ros_names.hpp"
#include "grf/yaml_text.hpp"
#include "scenario_obstacles.hpp"

namespace grf::schema {
namespace {

using yaml::formatDouble;
using yaml::formatInt;
using yaml::Range;

constexpr std::uint64_t kMaxRobots = 100000;
constexpr std::uint64_t kMaxProposals = 100000;
constexpr std::uint64_t kMaxDomain = 232;  // largest DDS domain id with the standard port mapping
constexpr std::uint64_t kMaxU64 = std::numeric_limits<std::uint64_t>::max();

// ---------------------------------------------------------------------------------------------
// Kinds of keys. `get` maps a Scenario (const or not) to the field, so one accessor serves both
// reading and writing.

template <typename Get>
Key number(const char* path, Get get, const Range& range = yaml::kAny) {
  return {path,
          [get, range](const yaml::Value& v, const yaml::Section&, Scenario& s) { get(s) = v.number(range); },
          [get](const Scenario& s) { return formatDouble(get(s)); },
          {},
          {}};
}

template <typename Get>
Key integer(const char* path, Get get, std::uint64_t lo, std::uint64_t hi) {
  return {path,
          [get, lo, hi](const yaml::Value& v, const yaml::Section&, Scenario& s) {
            using T = std::remove_reference_t<decltype(get(s))>;
            get(s) = static_cast<T>(v.unsignedInt(lo, hi));
          },
          [get](const Scenario& s) { return formatInt(get(s)); },
          {},
          {}};
}

template <typename Get, typename E, std::size_t N>
Key choice(const char* path, Get get, const yaml::EnumTable<E, N>& table) {
  return {path,
          [get, &table](const yaml::Value& v, const yaml::Section&, Scenario& s) { get(s) = v.enumeration(table); },
          [get, &table](const Scenario& s) { return std::string(yaml::enumName(table, get(s))); },
          {},
          {}};
}

template <typename Get>
Key flag(const char* path, Get get) {
  return {path,
          [get](const yaml::Value& v, const yaml::Section&, Scenario& s) { get(s) = v.boolean(); },
          [get](const Scenario& s) { return std::string(get(s) ? "true" : "false"); },
          {},
          {}};
}

// The key's name is the field's path in Scenario, so the two cannot drift apart.
#define GRF_FIELD(path) \
#path, [](auto& s) -> auto& { return s.path; }

// ---------------------------------------------------------------------------------------------
// Keys with their own checks

void readName(const yaml::Value& v, const yaml::Section&, Scenario& s) {
  s.name = v.string();
  bool ok = !s.name.empty() && std::all_of(s.name.begin(), s.name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_' ||
           ch == '.' || ch == '+';
  });
  if (!ok) {
    v.error("must be a non-empty name of letters, digits, '-', '_', '.', '+', got " + yaml::describe(v.node()));
  }
}

bool equalGroups(const Scenario& s) {
  const auto& g = s.group_sizes;
  return !g.empty() && std::all_of(g.begin(), g.end(), [&](std::uint32_t v) { return v == g[0]; });
}

std::uint32_t groupSize(const Scenario& s) { return s.group_sizes.empty() ? 1 : s.group_sizes[0]; }

void readGroupSizes(const yaml::Value& v, const yaml::Section&, Scenario& s) {
  const YAML::Node& n = v.node();
  if (!n.IsSequence() || n.size() == 0) {
    v.error("expected a non-empty list of group sizes, got " + yaml::describe(n));
  }
  std::vector<std::uint32_t> sizes;
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    yaml::Value item(v.source(), n[i], v.key() + "[" + std::to_string(i) + "]", n[i].Mark());
    auto size = item.unsignedInt(1, kMaxRobots);
    total += size;
    if (total > kMaxRobots) {
      item.error("the total number of robots must be <= " + formatInt(kMaxRobots));
    }
    sizes.push_back(static_cast<std::uint32_t>(size));
  }
  s.group_sizes = std::move(sizes);
}

// groups.count x groups.size, checked once both are read.
void checkGroupTotal(const yaml::Section& sec, const Scenario& s) {
  const std::uint64_t count = s.group_sizes.size();
  const std::uint64_t size = groupSize(s);
  if (count * size <= kMaxRobots) return;
  // Blame the key an override set, if one did, else the group size.
  auto overridden = [&](const std::string& k) {
    const auto& o = sec.source().overrides;
    return std::any_of(o.begin(), o.end(), [&](const yaml::Override& x) { return yaml::isUnder(sec.keyOf(k), x.key); });
  };
  std::string which = sec.has("size") ? "size" : "count";
  if (overridden("count") && !overridden("size")) which = "count";
  if (overridden("size")) which = "size";
  sec.error(which, "the total number of robots (" + formatInt(count) + " x " + formatInt(size) + " = " +
                       formatInt(count * size) + ") must be <= " + formatInt(kMaxRobots));
}

// world.wall_margin: after arena.half_width (the table's order), so that the clamp it leaves,
// [-(W - margin), W - margin], is checked against the final width.
void readWallMargin(const yaml::Value& v, const yaml::Section&, Scenario& s) {
  const double margin = v.number(yaml::kNonNegative);
  if (margin >= s.arena_half_width) {
    v.error("must be below arena.half_width (" + formatDouble(s.arena_half_width) + "), got " + formatDouble(margin));
  }
  s.world.wall_margin = margin;
}

// sampler.adaptive_sigma_max: after adaptive_sigma_min (the table's order), so that the bounds
// are checked against each other as given.
void readAdaptiveSigmaMax(const yaml::Value& v, const yaml::Section&, Scenario& s) {
  const double hi = v.number(yaml::kPositive);
  if (hi < s.sampler.adaptive_sigma_min) {
    v.error("must be >= sampler.adaptive_sigma_min (" + formatDouble(s.sampler.adaptive_sigma_min) + "), got " +
            formatDouble(hi));
  }
  s.sampler.adaptive_sigma_max = hi;
}

// run.source: peer and run.transport: star cannot work together; the error names whichever the
// file gave.
void readSource(const yaml::Value& v, const yaml::Section& sec, Scenario& s) {
  s.run.source = v.enumeration(kSources);
  if (s.run.source == NeighbourSource::Peer && s.controller == Controller::PsoOrca) {
    v.error(
        "peer is not available for controller pso-orca: it needs its own position and its neighbours' messages, "
        "which only the world's grf/sensing carries; use run.source: sensing");
  }
  if (s.run.source == NeighbourSource::Peer && !sec.has("transport") && s.run.transport == transport::kStar) {
    v.error(
        "peer needs agents to reach each other, and the default run.transport 'star' lets them "
        "discover only the world and the monitor: set run.transport to udp, shm or discovery");
  }
}

void readTransport(const yaml::Value& v, const yaml::Section&, Scenario& s) {
  std::string t = v.string();
  if (std::find(kTransports.begin(), kTransports.end(), t) == kTransports.end()) {
    v.error("unknown value '" + t + "' (allowed: " + yaml::joinNames(kTransports) + ")");
  }
  s.run.transport = t;
  if (transport::isStar(t) && s.run.source == NeighbourSource::Peer) {
    v.error("'" + t +
            "' lets agents discover only the world and the monitor, and run.source: peer "
            "needs agents to reach each other: use udp, shm or discovery");
  }
}

// A ROS 2 name (robots.*): a topic must be non-empty; the namespace may be empty and may hold {id}.
Key rosName(const char* path, std::string RobotParams::*field, bool is_namespace) {
  return {path,
          [field, is_namespace](const yaml::Value& v, const yaml::Section&, Scenario& s) {
            std::string name = v.string();
            if (name.empty() && !is_namespace) v.error("must be a ROS 2 topic name, got an empty string");
            const std::string why = ros::invalidRosName(name, is_namespace);
            if (!why.empty())
              v.error("'" + name + "' is not a valid ROS 2 " + (is_namespace ? "namespace" : "name") + ": " + why);
            s.robots.*field = std::move(name);
          },
          [field](const Scenario& s) { return yaml::quoted(s.robots.*field); },
          {},
          {}};
}

// ---------------------------------------------------------------------------------------------
// The table, in the order keys are written and listed in errors. Reading takes a section's own
// keys in this order, then its subsections.

std::vector<Key> makeKeys() {
  const Range kNotSix{std::nullopt, false, std::nullopt, false, 6.0};  // alpha = 6 divides by 0
  return {
      {"name", readName, [](const Scenario& s) { return yaml::quoted(s.name); }, {}, {}},
      integer(GRF_FIELD(seed), 0, kMaxU64),
      integer(GRF_FIELD(steps), 1, kMaxU64),
      choice(GRF_FIELD(controller), kControllers),
      choice(GRF_FIELD(safety), kSafeties),

      number(
          "arena.half_width", [](auto& s) -> auto& { return s.arena_half_width; }, yaml::kPositive),
      {"arena.obstacles",
       // After half_width (the table's order), so the arena check uses the final width.
       [](const yaml::Value& v, const yaml::Section&, Scenario& s) {
         s.obstacles = readObstacles(v, s.arena_half_width);
       },
       {},
       [](const Scenario& s) { return obstacleItems(s.obstacles); },
       {}},

      {"groups.count",
       [](const yaml::Value& v, const yaml::Section&, Scenario& s) {
         s.group_sizes.assign(v.unsignedInt(1, kMaxRobots), groupSize(s));
       },
       [](const Scenario& s) -> std::optional<std::string> {
         if (!equalGroups(s)) return std::nullopt;
         return formatInt(s.group_sizes.size());
       },
       {},
       {}},
      {"groups.size",
       [](const yaml::Value& v, const yaml::Section&, Scenario& s) {
         s.group_sizes.assign(s.group_sizes.size(), static_cast<std::uint32_t>(v.unsignedInt(1, kMaxRobots)));
       },
       [](const Scenario& s) -> std::optional<std::string> {
         if (!equalGroups(s)) return std::nullopt;
         return formatInt(s.group_sizes[0]);
       },
       {},
       {}},
      {"groups.sizes",
       readGroupSizes,
       [](const Scenario& s) -> std::optional<std::string> {
         if (equalGroups(s)) return std::nullopt;
         std::string out = "[";
         for (std::size_t i = 0; i < s.group_sizes.size(); ++i) {
           out += (i ? ", " : "") + formatInt(s.group_sizes[i]);
         }
         return out + "]";
       },
       {},
       {"groups.count", "groups.size"}},

      choice(GRF_FIELD(world.walls), kWallModes),
      {"world.wall_margin",
       readWallMargin,
       [](const Scenario& s) { return formatDouble(s.world.wall_margin); },
       {},
       {}},
      choice(GRF_FIELD(world.contact), kContactModes),
      number(GRF_FIELD(world.contact_distance), yaml::kPositive),

      choice(GRF_FIELD(model.profile), kProfiles),
      number(GRF_FIELD(model.dt), yaml::kPositive),
      number(GRF_FIELD(model.max_speed), yaml::kPositive),
      number(GRF_FIELD(model.sensing_range), yaml::kPositive),
      number(GRF_FIELD(model.potential.epsilon)),
      number(GRF_FIELD(model.potential.epsilon0), yaml::kPositive),
      number(GRF_FIELD(model.potential.r0), yaml::kPositive),
      number(GRF_FIELD(model.potential.alpha), kNotSix),
      number(GRF_FIELD(model.potential.distance_floor), yaml::kPositive),
      number(GRF_FIELD(model.pair_scale), yaml::kPositive),
      number(GRF_FIELD(model.obstacle_scale), yaml::kPositive),
      number(GRF_FIELD(model.charge_same)),
      number(GRF_FIELD(model.charge_other)),
      number(GRF_FIELD(model.charge_obstacle)),
      number(GRF_FIELD(model.obstacle_range), yaml::kPositive),
      number(GRF_FIELD(model.obstacle_spacing), yaml::kPositive),
      number(GRF_FIELD(model.safe_range), yaml::kNonNegative),
      number(GRF_FIELD(model.break_energy)),
      number(GRF_FIELD(model.mass), yaml::kPositive),
      number(GRF_FIELD(model.consensus_limit), yaml::kPositive),
      number(GRF_FIELD(model.kinetic_floor), yaml::kNonNegative),
      choice(GRF_FIELD(model.speed_limit), kSpeedLimits),

      integer(GRF_FIELD(sampler.proposals), 1, kMaxProposals),
      number(GRF_FIELD(sampler.sigma), yaml::kPositive),
      number(GRF_FIELD(sampler.temperature), yaml::kPositive),
      choice(GRF_FIELD(sampler.schedule), kSchedules),
      number(GRF_FIELD(sampler.cooling_rate), yaml::kUnitPositive),
      number(GRF_FIELD(sampler.temperature_min), yaml::kPositive),
      number(GRF_FIELD(sampler.burn_in), yaml::kUnitHalfOpen),
      choice(GRF_FIELD(sampler.output), kOutputs),
      choice(GRF_FIELD(sampler.proposal), kProposalDraws),
      number(GRF_FIELD(sampler.wide_sigma), yaml::kPositive),
      integer(GRF_FIELD(sampler.wide_every), 1, kMaxProposals),
      number(GRF_FIELD(sampler.adaptive_target), yaml::kUnitOpen),
      number(GRF_FIELD(sampler.adaptive_gain), yaml::kPositive),
      number(GRF_FIELD(sampler.adaptive_sigma_min), yaml::kPositive),
      {"sampler.adaptive_sigma_max",
       readAdaptiveSigmaMax,
       [](const Scenario& s) { return formatDouble(s.sampler.adaptive_sigma_max); },
       {},
       {}},

      number(GRF_FIELD(noise.level), yaml::kUnit),
      choice(GRF_FIELD(noise.mode), kNoiseModes),
      number(GRF_FIELD(init.spread), yaml::kUnitPositive),
      number(GRF_FIELD(metrics.cluster_range), yaml::kPositive),
      number(GRF_FIELD(metrics.robot_radius), yaml::kPositive),

      choice(GRF_FIELD(run.mode), kRunModes),
      number(GRF_FIELD(run.rate_hz), yaml::kPositive),
      number(GRF_FIELD(run.command_timeout_s), yaml::kPositive),
      number(GRF_FIELD(run.command_deadline_s), yaml::kPositive),
      {"run.source",
       readSource,
       [](const Scenario& s) { return std::string(yaml::enumName(kSources, s.run.source)); },
       {},
       {}},
      {"run.transport", readTransport, [](const Scenario& s) { return yaml::quoted(s.run.transport); }, {}, {}},
      integer(GRF_FIELD(run.domain), 0, kMaxDomain),

      choice(GRF_FIELD(gradient.energy), kGradientEnergies),
      number(GRF_FIELD(gradient.potential_gain), yaml::kPositive),
      number(GRF_FIELD(gradient.step_gain), yaml::kPositive),
      number(GRF_FIELD(gradient.difference), yaml::kPositive),

      number(GRF_FIELD(global_potential.same_distance), yaml::kPositive),
      number(GRF_FIELD(global_potential.other_distance), yaml::kPositive),
      number(GRF_FIELD(global_potential.gain), yaml::kPositive),
      number(GRF_FIELD(global_potential.damping), yaml::kNonNegative),

      number(GRF_FIELD(orca.radius), yaml::kPositive),
      number(GRF_FIELD(orca.time_horizon), yaml::kPositive),
      integer(GRF_FIELD(orca.max_neighbours), 1, kMaxRobots),
      // Unset follows model.sensing_range; written as the value in effect.
      {"orca.neighbour_distance",
       [](const yaml::Value& v, const yaml::Section&, Scenario& s) {
         s.orca.neighbour_distance = v.number(yaml::kPositive);
       },
       [](const Scenario& s) { return formatDouble(s.orca.neighbourDistance(s.model)); },
       {},
       {}},

      choice(GRF_FIELD(minimal.initial_heading), kMinimalHeadings),
      choice(GRF_FIELD(minimal.range), kMinimalRanges),
      flag(GRF_FIELD(minimal.wrap)),

      {"pso.update",
       [](const yaml::Value& v, const yaml::Section&, Scenario& s) {
         s.pso.update = v.enumeration(kPsoUpdates);
         // checkDistributedController names it when a distributed run is asked for.
         s.pso.update_location = yaml::location(v.source(), v.key(), v.mark());
       },
       [](const Scenario& s) { return std::string(yaml::enumName(kPsoUpdates, s.pso.update)); },
       {},
       {}},
      choice(GRF_FIELD(pso.clock), kPsoClocks),
      choice(GRF_FIELD(pso.initial_memory), kPsoInitialMemories),

      rosName("robots.namespace", &RobotParams::ros_namespace, true),
      rosName("robots.pose_topic", &RobotParams::pose_topic, false),
      choice(GRF_FIELD(robots.pose_type), kPoseMessages),
      rosName("robots.cmd_topic", &RobotParams::cmd_topic, false),
      choice(GRF_FIELD(robots.drive), kDrives),
      choice(GRF_FIELD(robots.command_frame), kCommandFrames),
      number(GRF_FIELD(robots.lookahead), yaml::kPositive),
      number(GRF_FIELD(robots.axle_length), yaml::kPositive),
      number(GRF_FIELD(robots.wheel_max_speed), yaml::kPositive),
      number(GRF_FIELD(robots.pose_timeout_s), yaml::kPositive),
      number(GRF_FIELD(robots.stop_distance), yaml::kNonNegative),

      number(GRF_FIELD(emulator.pose_rate_hz), yaml::kPositive),
      number(GRF_FIELD(emulator.integration_hz), yaml::kPositive),
      number(GRF_FIELD(emulator.position_noise), yaml::kNonNegative),
      number(GRF_FIELD(emulator.heading_noise), yaml::kNonNegative),
      number(GRF_FIELD(emulator.latency_s), yaml::kNonNegative),
      number(GRF_FIELD(emulator.dropout), yaml::kUnitHalfOpen),
  };
}

#undef GRF_FIELD

// Sections whose keys depend on each other.
void readModel(const yaml::Section&, Scenario& s, const Section::ReadKeys& read_keys) {
  read_keys();
  if (s.model.profile == Profile::Paper) {
    // The paper's defaults (derived from the explicit sensing range), then the file's keys
    // again so that every explicit value wins over them.
    applyPaperProfile(s.model);
    read_keys();
  }
}

void readGroups(const yaml::Section& sec, Scenario& s, const Section::ReadKeys& read_keys) {
  read_keys();
  if (!sec.has("sizes")) checkGroupTotal(sec, s);
}

// The sections, built from the keys' paths.
struct Tree {
  std::deque<Section> sections;  // a deque keeps their addresses; [0] is the top level
};

// "a.b.c" -> "a.b" and "c"; "c" -> "" and "c".
std::string parentOf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}
std::string leafOf(const std::string& path) { return path.substr(path.rfind('.') + 1); }

// The section at `path`, created (and entered in its parent) on first use.
Section& sectionAt(Tree& t, const std::string& path) {
  for (Section& sec : t.sections) {
    if (sec.path == path) return sec;
  }
  Section& parent = sectionAt(t, parentOf(path));
  Section& child = t.sections.emplace_back();
  child.path = path;
  parent.entries.push_back({leafOf(path), nullptr, &child});
  return child;
}

Tree makeTree(const std::vector<Key>& keys) {
  Tree t;
  t.sections.emplace_back();
  for (const Key& k : keys) {
    sectionAt(t, parentOf(k.path)).entries.push_back({leafOf(k.path), &k, nullptr});
  }
  sectionAt(t, "model").read = readModel;
  sectionAt(t, "groups").read = readGroups;
  return t;
}

}  // namespace

std::vector<std::string> Section::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.name);
  return out;
}

const std::vector<Key>& keys() {
  static const std::vector<Key> k = makeKeys();
  return k;
}

const Section& root() {
  static const Tree t = makeTree(keys());
  return t.sections.front();
}

const Key* findKey(const std::string& path) {
  for (const Key& k : keys()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

}  // namespace grf::schema
