// Run outputs: round-trip doubles, CSV headers and rows, summary.json, SVG snapshot.
#include "grf/run_output.hpp"
#include "text_files.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using grf::formatDouble;

// A fresh directory per test inside the build tree (so parallel builds do not collide).
fs::path testDir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(GRF_BINARY_DIR) / "test_outputs" / "run_output" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double parse(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "trailing text in '" << s << "'";
  return v;
}

void expectRoundTrip(double v) {
  const std::string s = formatDouble(v);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(s)), std::bit_cast<std::uint64_t>(v))
      << "'" << s << "' does not read back to the same double";
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// ----- formatDouble

TEST(RunOutputTest, FormatDoubleSpecialValues) {
  EXPECT_EQ(formatDouble(0.0), "0");
  EXPECT_EQ(formatDouble(-0.0), "-0");
  EXPECT_EQ(formatDouble(1.0), "1");
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(-2.5), "-2.5");
  EXPECT_EQ(formatDouble(1e308), "1e+308");
  using L = std::numeric_limits<double>;
  for (double v : {0.0, -0.0, 1e308, -1e308, L::max(), L::lowest(), L::min(), -L::min(), L::denorm_min(),
                   -L::denorm_min(), 4.9406564584124654e-324 * 12345, 1.0 / 3.0, 2.0 / 3.0, 0.1 + 0.2,
                   123456789012345678.0, 1e-300, 5e-324, 2.2250738585072009e-308}) {
    expectRoundTrip(v);
  }
  EXPECT_EQ(formatDouble(L::infinity()), "inf");
  EXPECT_EQ(formatDouble(-L::infinity()), "-inf");
  EXPECT_TRUE(std::isnan(parse(formatDouble(L::quiet_NaN()))));
}

TEST(RunOutputTest, FormatDoubleRoundTripsRandomDoubles) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const double v = std::bit_cast<double>(rng());  // every exponent, denormals included
    if (!std::isfinite(v)) continue;
    expectRoundTrip(v);
    ++checked;
  }
  for (int k = 0; k < 100000; ++k) expectRoundTrip(u(rng));
  EXPECT_GT(checked, 190000);
  // Shortest: no more than 17 significant digits.
  EXPECT_LE(formatDouble(0.1 + 0.2).size(), std::string("0.30000000000000004").size());
}

// ----- metrics.csv

TEST(RunOutputTest, MetricsCsvHeaderAndRows) {
  const fs::path p = testDir() / "metrics.csv";
  {
    grf::MetricsCsvWriter w(p.string(), 2);
    grf::SwarmMetrics m;
    m.step = 3;
    m.clusters = 4;
    m.cohesion = 0.5;
    m.velocity_error = 0.25;
    m.collisions = 1;
    m.group_clusters = {3, 1};
    m.group_cohesion = {0.5, 0.1};
    m.group_velocity_error = {0.25, 0.0};
    w.write(m);
    m.step = 4;
    m.cohesion = 1.0 / 3.0;
    w.write(m);
    w.flush();
  }
  const auto ls = grf::test::splitLines(grf::test::readFile(p));
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_EQ(ls[0],
            "step,clusters,cohesion,velocity_error,collisions,clusters_g0,clusters_g1,cohesion_g0,"
            "cohesion_g1,velocity_error_g0,velocity_error_g1");
  EXPECT_EQ(ls[1], "3,4,0.5,0.25,1,3,1,0.5,0.1,0.25,0");
  EXPECT_EQ(ls[2], "4,4," + formatDouble(1.0 / 3.0) + ",0.25,1,3,1,0.5,0.1,0.25,0");
  EXPECT_EQ(parse(fields(ls[2])[2]), 1.0 / 3.0);
}

TEST(RunOutputTest, MetricsCsvWithoutGroupsAndShortVectors) {
  const fs::path dir = testDir();
  {
    grf::MetricsCsvWriter w((dir / "none.csv").string(), 0);
    grf::SwarmMetrics m;
    w.write(m);
  }
  EXPECT_EQ(grf::test::readFile(dir / "none.csv"), "step,clusters,cohesion,velocity_error,collisions\n0,0,0,0,0\n");
  {
    grf::MetricsCsvWriter w((dir / "short.csv").string(), 3);
    grf::SwarmMetrics m;  // per-group vectors empty: the fields stay empty, columns line up
    w.write(m);
  }
  const auto ls = grf::test::splitLines(grf::test::readFile(dir / "short.csv"));
  ASSERT_EQ(ls.size(), 2u);
  EXPECT_EQ(fields(ls[0]).size(), 5u + 9u);
  EXPECT_EQ(fields(ls[1]).size(), 5u + 9u);
}

// ----- trajectory.csv

TEST(RunOutputTest, TrajectoryCsvHeaderAndRows) {
  const fs::path p = testDir() / "trajectory.csv";
  {
    grf::TrajectoryCsvWriter w(p.string());
    grf::SwarmState s;
    s.step = 0;
    s.robots = {{0, 0, {1.5, -2.0}, {0.1, 0.0}}, {1, 2, {-0.0, 3.0}, {-1.0, 1.0 / 3.0}}};
    w.write(s);
    s.step = 1;
    s.robots[0].position = {1.502, -2.0};
    w.write(s);
    w.flush();
  }
  const auto ls = grf::test::splitLines(grf::test::readFile(p));
  ASSERT_EQ(ls.size(), 5u);
  EXPECT_EQ(ls[0], "step,id,group,x,y,vx,vy");
  EXPECT_EQ(ls[1], "0,0,0,1.5,-2,0.1,0");
  EXPECT_EQ(ls[2], "0,1,2,-0,3,-1," + formatDouble(1.0 / 3.0));
  EXPECT_EQ(ls[3], "1,0,0,1.502,-2,0.1,0");
  EXPECT_EQ(ls[4], "1" + ls[2].substr(1));
}

TEST(RunOutputTest, TrajectoryCsvRoundTripsALargeSwarmExactly) {
  const fs::path p = testDir() / "trajectory.csv";
  std::mt19937_64 rng(77);
  std::vector<grf::SwarmState> steps;
  {
    grf::TrajectoryCsvWriter w(p.string());
    for (std::uint64_t t = 0; t < 5; ++t) {
      grf::SwarmState s;
      s.step = 18446744073709551610ull + t;  // the widest steps
      for (std::uint32_t i = 0; i < 700; ++i) {
        const auto d = [&] {
          double v;
          do v = std::bit_cast<double>(rng());
          while (!std::isfinite(v));
          return v;
        };
        s.robots.push_back({i * 6151u, 4294967295u - i, {d(), d()}, {d(), d()}});
      }
      w.write(s);
      steps.push_back(std::move(s));
    }
  }
  const auto ls = grf::test::splitLines(grf::test::readFile(p));
  ASSERT_EQ(ls.size(), 1u + 5u * 700u);
  std::size_t k = 1;
  for (const auto& s : steps) {
    for (const auto& r : s.robots) {
      const auto f = fields(ls[k++]);
      ASSERT_EQ(f.size(), 7u);
      EXPECT_EQ(std::stoull(f[0]), s.step);
      EXPECT_EQ(std::stoull(f[1]), r.id);
      EXPECT_EQ(std::stoull(f[2]), r.group);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(f[3])), std::bit_cast<std::uint64_t>(r.position.x));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(f[4])), std::bit_cast<std::uint64_t>(r.position.y));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(f[5])), std::bit_cast<std::uint64_t>(r.velocity.x));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(f[6])), std::bit_cast<std::uint64_t>(r.velocity.y));
    }
  }
}

TEST(RunOutputTest, WritersNameThePathTheyCannotOpen) {
  const std::string bad = (testDir() / "no_such_dir" / "out.file").string();
  const auto expectThrowsNaming = [&](auto&& f) {
    try {
      f();
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  };
  expectThrowsNaming([&] { grf::MetricsCsvWriter w(bad, 2); });
  expectThrowsNaming([&] { grf::TrajectoryCsvWriter w(bad); });
  expectThrowsNaming([&] { grf::writeSummaryJson(bad, grf::RunSummary{}); });
  expectThrowsNaming([&] { grf::writeSnapshotSvg(bad, grf::SwarmState{}, grf::Scenario{}); });
}

// ----- summary.json

TEST(RunOutputTest, SummaryJsonParsesBackWithTheRightKeys) {
  const fs::path dir = testDir();
  grf::RunSummary s;
  s.scenario = "segregation_150_15";
  s.seed = 9223372036854775813ull;  // above INT64_MAX: must stay unsigned and exact
  s.steps = 20000;
  s.robots = 150;
  s.groups = 15;
  s.min_clusters = 17;
  s.first_step_at_min = 19876;
  s.first_step_at_groups = std::nullopt;
  s.final_metrics.clusters = 18;
  s.final_metrics.cohesion = 1.0 / 3.0;
  s.final_metrics.velocity_error = 0.125;
  s.final_metrics.collisions = 2;
  s.wall_s = 12.5;
  s.robot_steps_per_s = 240000.0;
  s.interrupted = true;
  s.controller = "gradient";
  grf::writeSummaryJson((dir / "summary.json").string(), s);

  const auto j = nlohmann::json::parse(grf::test::readFile(dir / "summary.json"));
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"scenario", "seed", "steps", "robots", "groups", "min_clusters",
                                         "first_step_at_min", "first_step_at_groups", "final", "wall_s",
                                         "robot_steps_per_s", "interrupted", "controller"}));
  EXPECT_EQ(j["scenario"], "segregation_150_15");
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 9223372036854775813ull);
  EXPECT_EQ(j["steps"], 20000);
  EXPECT_EQ(j["robots"], 150);
  EXPECT_EQ(j["groups"], 15);
  EXPECT_EQ(j["min_clusters"], 17);
  EXPECT_EQ(j["first_step_at_min"], 19876);
  EXPECT_TRUE(j["first_step_at_groups"].is_null());
  ASSERT_TRUE(j["final"].is_object());
  EXPECT_EQ(j["final"].size(), 4u);
  EXPECT_EQ(j["final"]["clusters"], 18);
  EXPECT_EQ(j["final"]["cohesion"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["final"]["velocity_error"].get<double>(), 0.125);
  EXPECT_EQ(j["final"]["collisions"], 2);
  EXPECT_EQ(j["wall_s"].get<double>(), 12.5);
  EXPECT_EQ(j["robot_steps_per_s"].get<double>(), 240000.0);
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["controller"], "gradient");

  // Reached the groups: a number, and first_step_at_min null when never set.
  s.first_step_at_groups = 4321;
  s.first_step_at_min = std::nullopt;
  grf::writeSummaryJson((dir / "summary2.json").string(), s);
  const auto j2 = nlohmann::json::parse(grf::test::readFile(dir / "summary2.json"));
  EXPECT_EQ(j2["first_step_at_groups"], 4321);
  EXPECT_TRUE(j2["first_step_at_min"].is_null());
}

// ----- snapshot SVG

TEST(RunOutputTest, SnapshotSvgHasOneCirclePerRobot) {
  const fs::path p = testDir() / "snapshot.svg";
  grf::Scenario sc;
  sc.name = "mixed <A&B>";
  sc.obstacles.segments.push_back({{-1.0, -1.0}, {1.0, -1.0}});
  sc.obstacles.segments.push_back({{1.0, -1.0}, {1.0, 1.0}});
  sc.obstacles.circles.push_back({{2.0, 2.0}, 0.5});
  grf::SwarmState s;
  s.step = 1234;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-4.5, 4.5);
  for (std::uint32_t i = 0; i < 37; ++i) s.robots.push_back({i, i % 14, {u(rng), u(rng)}, {0.0, 0.0}});
  grf::writeSnapshotSvg(p.string(), s, sc);

  const std::string svg = grf::test::readFile(p);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<circle"), 37);
  EXPECT_EQ(count(svg, "<line"), 2);
  EXPECT_EQ(count(svg, "<ellipse"), 1);
  EXPECT_NE(svg.find("mixed &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("<A&B>"), std::string::npos);
  EXPECT_NE(svg.find("step 1234"), std::string::npos);
  // Robots have the scenario's radius; y axis up (SVG y is the negated world y).
  EXPECT_NE(svg.find("r=\"" + formatDouble(sc.metrics.robot_radius) + "\""), std::string::npos);
  const auto& r0 = s.robots[0];
  EXPECT_NE(svg.find("cx=\"" + formatDouble(r0.position.x) + "\" cy=\"" + formatDouble(-r0.position.y) + "\""),
            std::string::npos);
  // Groups 0 and 12 share a colour (palette of 12); 0 and 1 differ.
  const auto fillOf = [&](std::size_t robot) {
    std::size_t at = 0;
    for (std::size_t k = 0; k <= robot; ++k) at = svg.find("<circle", at + 1);
    const std::size_t f = svg.find("fill=\"", at) + 6;
    return svg.substr(f, svg.find('"', f) - f);
  };
  EXPECT_EQ(fillOf(0), fillOf(12));
  EXPECT_NE(fillOf(0), fillOf(1));

  // No robots: no circles, still a valid document.
  grf::writeSnapshotSvg(p.string(), grf::SwarmState{}, grf::Scenario{});
  const std::string empty = grf::test::readFile(p);
  EXPECT_EQ(count(empty, "<circle"), 0);
  EXPECT_EQ(empty.substr(empty.size() - 7), "</svg>\n");
}

}  // namespace
