// SimRunOptions::metrics_stride: metrics computed only every N steps (and at the last) leave
// the run itself as it is, and give exactly the every-step run's metrics at those steps.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"
#include "text_files.hpp"

namespace grf {
namespace {

struct StridedRun {
  RunSummary summary;
  std::string trajectory;
  std::vector<std::string> metrics;  // metrics.csv, header first
  std::vector<std::uint64_t> seen;   // steps on_step was called for
};

StridedRun runWithStride(const Scenario& s, std::uint64_t stride, const std::string& tag, bool stop_at_groups = false) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("grf_metrics_stride_" + tag);
  std::filesystem::remove_all(dir);
  StridedRun r;
  SimRunOptions o;
  o.threads = 2;
  o.out_dir = dir.string();
  o.trajectory = true;
  o.metrics_stride = stride;
  o.stop_at_groups = stop_at_groups;
  o.on_step = [&r](const SwarmMetrics& m, int) { r.seen.push_back(m.step); };
  r.summary = runSimulation(s, o);
  r.trajectory = test::readFile(dir / "trajectory.csv");
  r.metrics = test::splitLines(test::readFile(dir / "metrics.csv"));
  return r;
}

// 2 groups of 5 in a small arena: they reach 2 clusters within the run.
Scenario small(std::uint64_t steps) {
  return parseScenario("name: stride\nseed: 3\nsteps: " + std::to_string(steps) +
                           "\narena: {half_width: 1.0}\ngroups: {count: 2, size: 5}\n",
                       "<metrics_stride>");
}

TEST(MetricsStride, SameTrajectoryAndTheSameMetricsAtTheStridesSteps) {
  const Scenario s = small(103);
  const StridedRun every = runWithStride(s, 1, "every");
  const StridedRun strided = runWithStride(s, 10, "ten");
  EXPECT_EQ(every.trajectory, strided.trajectory);
  ASSERT_EQ(every.metrics.size(), 1u + 104u);  // header, steps 0..103
  // Steps 0, 10, ..., 100 and the last, 103: the very rows of the every-step run.
  std::vector<std::string> expected{every.metrics[0]};
  for (std::uint64_t step = 0; step <= 100; step += 10) expected.push_back(every.metrics[1 + step]);
  expected.push_back(every.metrics[1 + 103]);
  EXPECT_EQ(strided.metrics, expected);
  EXPECT_EQ(strided.seen, (std::vector<std::uint64_t>{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 103}));
  EXPECT_EQ(strided.summary.final_metrics.step, 103u);
  EXPECT_EQ(strided.summary.final_metrics.cohesion, every.summary.final_metrics.cohesion);
}

TEST(MetricsStride, TheFirstStepAtTheGroupsIsOnTheStride) {
  const Scenario s = small(400);
  const StridedRun every = runWithStride(s, 1, "groups1", true);
  ASSERT_TRUE(every.summary.first_step_at_groups.has_value()) << "the scenario should reach 2 clusters";
  const std::uint64_t first = *every.summary.first_step_at_groups;
  const StridedRun strided = runWithStride(s, 7, "groups7", true);
  ASSERT_TRUE(strided.summary.first_step_at_groups.has_value());
  const std::uint64_t at = *strided.summary.first_step_at_groups;
  EXPECT_EQ(at % 7, 0u);
  EXPECT_GE(at, first);
  // It stopped there, as the every-step run stopped at its first.
  EXPECT_EQ(strided.summary.steps, at);
  EXPECT_EQ(every.summary.steps, first);
}

TEST(MetricsStride, OneIsEveryStep) {
  const Scenario s = small(30);
  const StridedRun a = runWithStride(s, 1, "one_a");
  Scenario same = s;
  const StridedRun b = runWithStride(same, 1, "one_b");
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_EQ(a.seen.size(), 31u);
}

}  // namespace
}  // namespace grf
