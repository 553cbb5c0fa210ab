#include "grf/dds/world_follower.hpp"

#include <spdlog/spdlog.h>

#include "grf/dds/convert.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"

namespace grf::dds {

namespace fdds = eprosima::fastdds::dds;

WorldFollower::WorldFollower(Participant& participant, Notifier* notifier, std::vector<std::string> overrides,
                             double wait_s)
    : participant_(participant),
      overrides_(std::move(overrides)),
      watch_(wait_s),
      guard_(std::string(topics::kWorld)),
      reader_(std::make_unique<Reader<grf_msgs::WorldInfoPubSubType>>(
          participant, topics::kWorld, readerQos(TopicKind::World, QosSettings{}), notifier)),
      in_(std::make_unique<grf_msgs::WorldInfo>()),
      notifier_(notifier) {}

WorldFollower::~WorldFollower() = default;

WorldFollower::Taken WorldFollower::take(const OnChange& on_change) {
  Taken taken;
  if (!reader_) return taken;
  fdds::SampleInfo si;
  while (reader_->take(*in_, si)) {
    if (!si.valid_data) continue;
    Reject r = checkWorldInfo(*in_);
    std::string detail = "run " + in_->run_id().to_string();
    if (r == Reject::None) {
      try {
        const Scenario s = scenarioFromWorldInfo(*in_, overrides_);
        if (s.robotCount() != in_->robot_count() || s.groupCount() != in_->group_count()) {
          r = Reject::Invalid;
          detail += ": robot or group count disagrees with its scenario";
        }
      } catch (const std::exception& e) {
        r = Reject::Invalid;
        detail += std::string(": ") + e.what();
      }
    }
    if (!guard_.accept(r, detail)) continue;
    const Change change = watch_.onWorldInfo(in_->run_id().to_string(), in_->ended(), WorldWatch::Clock::now());
    on_change(change);
    if (change == Change::Replaced) continue;  // keep following the run followed so far
    if (writer_.isDefined() && si.publication_handle != writer_ && change == Change::None && !watch_.over()) {
      // Another writer of the same run: a restarted world (maybe back before our lease of the
      // old one lapsed).
      spdlog::info("a restarted world took over run {}: resuming", watch_.runId());
      taken.taken_over = true;
    }
    writer_ = si.publication_handle;
    if (!info_) {
      spdlog::info("world found: run {}", in_->run_id().to_string());
      taken.first = true;
    }
    info_ = std::move(in_);
    in_ = std::make_unique<grf_msgs::WorldInfo>();
    taken.got = true;
  }
  return taken;
}

void WorldFollower::poll(const OnChange& on_change) {
  const auto now = WorldWatch::Clock::now();
  if (reader_) on_change(watch_.onAlive(reader_->writersAlive(), now));
  on_change(watch_.poll(now));
}

bool WorldFollower::waitForWorld(const std::atomic<bool>& stop, const OnChange& on_change) {
  using Clock = std::chrono::steady_clock;
  auto next_log = Clock::now() + std::chrono::seconds(5);
  while (!stop.load()) {
    const auto seen = notifier_->generation();
    if (take(on_change).got) return true;
    if (Clock::now() >= next_log) {
      spdlog::info("waiting for a world on domain {} (grf/world)", participant_.options().domain);
      next_log = Clock::now() + std::chrono::seconds(5);
    }
    notifier_->wait(seen, std::chrono::milliseconds(100));
  }
  return false;
}

Scenario WorldFollower::scenario() const { return scenarioFromWorldInfo(*info_, overrides_); }

ObstacleSet WorldFollower::obstacles() const { return obstaclesFromWorldInfo(*info_); }

}  // namespace grf::dds
