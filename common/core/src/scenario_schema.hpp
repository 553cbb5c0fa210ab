// The keys of a scenario file, in one table: it drives the allowed keys, reading (with each
// key's checks), writing and `--set` (scenario.cpp and scenario_overrides.cpp walk it).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grf/scenario.hpp"
#include "grf/yaml_read.hpp"

namespace grf::schema {

// One key, named by its dotted path ("model.potential.alpha").
struct Key {
  std::string path;
  // Reads the value (from the file or an override) into the scenario, with its checks; `sec`
  // is the key's section, for rules across keys.
  std::function<void(const yaml::Value& v, const yaml::Section& sec, Scenario& s)> read;
  // The value as one line of YAML; nullopt leaves the key out (groups: count and size, or
  // sizes).
  std::function<std::optional<std::string>(const Scenario& s)> write;
  // Instead of `write`: the value as a block list of one-line items ("[]" when empty).
  std::function<std::vector<std::string>(const Scenario& s)> write_items;
  // Keys of the same section this one cannot be combined with. Reading rejects both together
  // (the error names this key); an override of either side drops the other from the file.
  std::vector<std::string> excludes;
};

// A map of the file: its keys and subsections in table order (the order they are read in,
// written in and listed in errors).
struct Section {
  struct Entry {
    std::string name;
    const Key* key = nullptr;          // a key ...
    const Section* section = nullptr;  // ... or a subsection
  };
  using ReadKeys = std::function<void()>;

  std::string path;  // "" at the top level
  std::vector<Entry> entries;
  // Reads the section where its keys depend on each other; `read_keys` reads its keys, then
  // its subsections. Null: read_keys alone.
  std::function<void(const yaml::Section& sec, Scenario& s, const ReadKeys& read_keys)> read;

  std::vector<std::string> names() const;
};

// Every key in table order.
const std::vector<Key>& keys();
// The top level, built from the keys' paths.
const Section& root();
// The key at `path`, or null.
const Key* findKey(const std::string& path);

// ---------------------------------------------------------------------------------------------
// The file's names of enum values

inline constexpr yaml::EnumTable<Controller, 5> kControllers{{{"grf", Controller::Grf},
                                                              {"gradient", Controller::Gradient},
                                                              {"global-potential", Controller::GlobalPotential},
                                                              {"minimal", Controller::Minimal},
                                                              {"pso-orca", Controller::PsoOrca}}};
inline constexpr yaml::EnumTable<Profile, 2> kProfiles{{{"reference", Profile::Reference}, {"paper", Profile::Paper}}};
inline constexpr yaml::EnumTable<SpeedLimit, 2> kSpeedLimits{
    {{"box", SpeedLimit::Box}, {"euclidean", SpeedLimit::Euclidean}}};
inline constexpr yaml::EnumTable<TemperatureSchedule, 2> kSchedules{
    {{"constant", TemperatureSchedule::Constant}, {"geometric", TemperatureSchedule::Geometric}}};
inline constexpr yaml::EnumTable<SamplerOutput, 2> kOutputs{
    {{"mean", SamplerOutput::Mean}, {"sample", SamplerOutput::Sample}}};
inline constexpr yaml::EnumTable<ProposalDraws, 4> kProposalDraws{{{"normal", ProposalDraws::Normal},
                                                                   {"published", ProposalDraws::Published},
                                                                   {"mixture", ProposalDraws::Mixture},
                                                                   {"adaptive", ProposalDraws::Adaptive}}};
inline constexpr yaml::EnumTable<GradientEnergy, 2> kGradientEnergies{
    {{"potential", GradientEnergy::Potential}, {"full", GradientEnergy::Full}}};
inline constexpr yaml::EnumTable<WallMode, 2> kWallModes{{{"solid", WallMode::Solid}, {"open", WallMode::Open}}};
inline constexpr yaml::EnumTable<ContactMode, 2> kContactModes{
    {{"none", ContactMode::None}, {"push-out", ContactMode::PushOut}}};
inline constexpr yaml::EnumTable<MinimalHeading, 2> kMinimalHeadings{
    {{"zero", MinimalHeading::Zero}, {"velocity", MinimalHeading::Velocity}}};
inline constexpr yaml::EnumTable<MinimalRange, 2> kMinimalRanges{
    {{"unlimited", MinimalRange::Unlimited}, {"sensing", MinimalRange::Sensing}}};
inline constexpr yaml::EnumTable<PsoUpdate, 2> kPsoUpdates{
    {{"synchronous", PsoUpdate::Synchronous}, {"sequential", PsoUpdate::Sequential}}};
inline constexpr yaml::EnumTable<PsoClock, 2> kPsoClocks{
    {{"step", PsoClock::Step}, {"double-step", PsoClock::DoubleStep}}};
inline constexpr yaml::EnumTable<PsoInitialMemory, 2> kPsoInitialMemories{
    {{"empty", PsoInitialMemory::Empty}, {"uninitialised", PsoInitialMemory::Uninitialised}}};
inline constexpr yaml::EnumTable<Safety, 2> kSafeties{{{"none", Safety::None}, {"orca", Safety::Orca}}};
inline constexpr yaml::EnumTable<NoiseMode, 2> kNoiseModes{
    {{"per_observation", NoiseMode::PerObservation}, {"per_robot", NoiseMode::PerRobot}}};
inline constexpr yaml::EnumTable<RunMode, 3> kRunModes{
    {{"lockstep", RunMode::LockStep}, {"realtime", RunMode::RealTime}, {"bridge", RunMode::Bridge}}};
inline constexpr yaml::EnumTable<DriveKind, 2> kDrives{
    {{"holonomic", DriveKind::Holonomic}, {"diff_drive", DriveKind::DiffDrive}}};
inline constexpr yaml::EnumTable<CommandFrame, 2> kCommandFrames{
    {{"world", CommandFrame::World}, {"body", CommandFrame::Body}}};
inline constexpr yaml::EnumTable<PoseMessage, 2> kPoseMessages{
    {{"pose_stamped", PoseMessage::PoseStamped}, {"odometry", PoseMessage::Odometry}}};
inline constexpr yaml::EnumTable<NeighbourSource, 2> kSources{
    {{"sensing", NeighbourSource::Sensing}, {"peer", NeighbourSource::Peer}}};

/// The run.transport names the reader accepts (the profiles of deploy/fastdds/).
inline const std::vector<std::string> kTransports{std::string(transport::kShm), std::string(transport::kUdp),
                                                  std::string(transport::kStar), std::string(transport::kDiscovery),
                                                  std::string(transport::kSecure)};

}  // namespace grf::schema
