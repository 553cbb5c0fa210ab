// fuzz_scenario: the scenario file parser with `--set key=value` overrides (common/core:
// parseScenario, as grf-sim, grf-world, grf-agent, grf-monitor and grf-launch call it).
//
// Input: up to 8 leading lines "--set KEY=VALUE" (the overrides, in order), then the scenario
// YAML. Expected: a ScenarioError (what the programs print as "file:line: key: ..." and exit 2
// on). A finding: any other exception, a crash, UB, a hang, or a broken invariant:
//   - every error names where it came from: "fuzz.yaml..." or "--set ..." first;
//   - a scenario that parsed, written back as the run outputs write it (scenarioToYaml, every
//     key), parses again, to a scenario that writes the same YAML (a fixed point);
//   - the robot count is within its bound and groupOfRobots() has one group per robot.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "grf/scenario.hpp"

namespace {

const std::string kOrigin = "fuzz.yaml";
constexpr std::uint32_t kMaxRobots = 100000;  // the schema's bound (scenario_schema.cpp)

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

void checkError(const grf::ScenarioError& e) {
  const std::string what = e.what();
  if (!startsWith(what, kOrigin) && !startsWith(what, "--set ")) {
    grf::fuzz::finding("a ScenarioError that names neither the file nor an override: %s", what.c_str());
  }
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view in = grf::fuzz::asText(data, size);
  const std::vector<std::string> overrides = grf::fuzz::takeMarkedLines(in, "--set ", 8);
  const std::string yaml(in);

  grf::Scenario s;
  try {
    s = grf::parseScenario(yaml, kOrigin, overrides);
  } catch (const grf::ScenarioError& e) {
    checkError(e);
    grf::fuzz::note("error: %s", e.what());
    return 0;
  }

  if (s.robotCount() == 0 || s.robotCount() > kMaxRobots) {
    grf::fuzz::finding("a scenario of %u robots was accepted", s.robotCount());
  }
  if (s.groupOfRobots().size() != s.robotCount()) grf::fuzz::finding("groupOfRobots() disagrees with robotCount()");

  // The run outputs' scenario.yaml: parsed again, the same scenario.
  const std::string written = grf::scenarioToYaml(s);
  grf::Scenario again;
  try {
    again = grf::parseScenario(written, kOrigin);
  } catch (const grf::ScenarioError& e) {
    grf::fuzz::finding("the scenario as written back does not parse: %s\n--- written:\n%s", e.what(), written.c_str());
  }
  const std::string rewritten = grf::scenarioToYaml(again);
  if (rewritten != written) {
    grf::fuzz::finding("the scenario written back parses to another scenario, %s",
                       grf::fuzz::firstDifference(written, rewritten).c_str());
  }
  grf::fuzz::note("accepted: %s, %u robots", s.name.c_str(), s.robotCount());
  return 0;
}
