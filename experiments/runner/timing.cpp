// Invocation records and OUT/timing.json: the measured times of a batch (timing.hpp).
#include "timing.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

namespace grf::experiments {
namespace fs = std::filesystem;
namespace {

constexpr const char* kBatchLog = "batches.json";
constexpr const char* kShardLogs = "batches";

// The host's name as a file-name part: characters other than letters, digits, '.', '-' and '_'
// become '_'.
std::string hostName() {
  char name[HOST_NAME_MAX + 1] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown-host";
  std::string host(name);
  for (char& c : host) {
    const bool plain =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!plain) c = '_';
  }
  return host;
}

nlohmann::json readLog(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in).at("invocations");
  } catch (const std::exception& ex) {
    throw std::runtime_error(path.string() + ": not a batch log (" + ex.what() + ")");
  }
}

// Every record: batches.json's, then each shard file's (in name order, so the same folder
// always lists them the same way), each with the file it came from.
nlohmann::json readInvocations(const fs::path& out) {
  nlohmann::json all = nlohmann::json::array();
  std::vector<fs::path> files;
  if (fs::exists(out / kBatchLog)) files.push_back(out / kBatchLog);
  std::vector<fs::path> shard_files;
  if (fs::is_directory(out / kShardLogs)) {
    for (const auto& f : fs::directory_iterator(out / kShardLogs))
      if (f.path().extension() == ".json") shard_files.push_back(f.path());  // not *.json.tmp
  }
  std::sort(shard_files.begin(), shard_files.end());
  files.insert(files.end(), shard_files.begin(), shard_files.end());
  for (const fs::path& file : files) {
    const nlohmann::json log = readLog(file);
    if (!log.is_array()) throw std::runtime_error(file.string() + ": not a batch log (invocations is not a list)");
    for (nlohmann::json record : log) {
      record["file"] = file.lexically_relative(out).generic_string();
      all.push_back(std::move(record));
    }
  }
  return all;
}

nlohmann::json invocationRecord(double wall_s, std::size_t runs_executed, unsigned jobs,
                                const std::optional<Shard>& shard) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char utc[32];
  std::strftime(utc, sizeof utc, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  nlohmann::json record{{"utc", utc},   {"wall_s", wall_s},   {"runs_executed", runs_executed},
                        {"jobs", jobs}, {"host", hostName()}, {"pid", static_cast<long long>(getpid())}};
  record["shard"] = shard ? nlohmann::json(shardName(*shard)) : nlohmann::json(nullptr);
  return record;
}

// A shard's record in a new file of its own: written aside, then hard-linked to the first free
// name (a link fails if the name exists, so two writers never overwrite each other's record,
// and a reader never sees a half-written one).
void writeShardRecord(const fs::path& out, const Shard& shard, const nlohmann::json& record) {
  const fs::path dir = out / kShardLogs;
  fs::create_directories(dir);
  const std::string stem = "shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + "-" +
                           record.at("host").get<std::string>() + "-" +
                           std::to_string(record.at("pid").get<long long>());
  const fs::path tmp = dir / (stem + ".json.tmp");
  std::ofstream(tmp) << nlohmann::json{{"invocations", {record}}}.dump(1) << "\n";
  for (int n = 1;; ++n) {
    const fs::path target = dir / (n == 1 ? stem + ".json" : stem + "-" + std::to_string(n) + ".json");
    std::error_code ec;
    fs::create_hard_link(tmp, target, ec);
    if (!ec) break;
    if (ec != std::errc::file_exists)
      throw fs::filesystem_error("cannot record the shard's invocation", tmp, target, ec);
  }
  fs::remove(tmp);
}

}  // namespace

void recordInvocation(const fs::path& out, double wall_s, std::size_t runs_executed, unsigned jobs,
                      const std::optional<Shard>& shard) {
  const nlohmann::json record = invocationRecord(wall_s, runs_executed, jobs, shard);
  if (shard) {
    writeShardRecord(out, *shard, record);
    return;
  }
  nlohmann::json list = fs::exists(out / kBatchLog) ? readLog(out / kBatchLog) : nlohmann::json::array();
  list.push_back(record);
  fs::create_directories(out);
  const fs::path tmp = out / "batches.json.tmp";
  std::ofstream(tmp) << nlohmann::json{{"invocations", list}}.dump(1) << "\n";
  fs::rename(tmp, out / kBatchLog);
}

void writeTiming(const Experiment& e, const std::vector<RunSpec>& runs, const fs::path& out, double this_call_wall_s) {
  const nlohmann::json invocations = readInvocations(out);
  double batch_wall_s = this_call_wall_s;
  std::set<std::string> hosts;
  if (!invocations.empty()) {
    batch_wall_s = 0.0;
    for (const auto& i : invocations) {
      batch_wall_s += i.at("wall_s").get<double>();
      if (i.contains("host")) hosts.insert(i.at("host").get<std::string>());
    }
  }
  nlohmann::json doc;
  doc["experiment"] = e.name;
  doc["batch_wall_s"] = batch_wall_s;
  doc["invocation_count"] = invocations.size();
  doc["hosts"] = hosts;
  doc["invocations"] = invocations;
  nlohmann::json configs = nlohmann::json::array();
  for (const Configuration& c : e.configurations) {
    nlohmann::json methods = nlohmann::json::array();
    for (const Method& method : e.methods) {
      double wall = 0.0, robot_steps = 0.0;
      std::uint32_t finished = 0;
      for (const RunSpec& r : runs) {
        if (r.configuration != c.name || r.method != method.name || !runFinished(r.dir)) continue;
        std::ifstream in(r.dir / "summary.json");
        const auto s = nlohmann::json::parse(in);
        ++finished;
        wall += s.at("wall_s").get<double>();
        robot_steps += s.at("steps").get<double>() * s.at("robots").get<double>();
      }
      methods.push_back({{"method", method.name},
                         {"runs", finished},
                         {"run_wall_s_sum", wall},
                         {"robot_steps", robot_steps},
                         {"robot_steps_per_s", wall > 0 ? robot_steps / wall : 0.0},
                         {"us_per_robot_step", robot_steps > 0 ? wall * 1e6 / robot_steps : 0.0}});
    }
    configs.push_back({{"name", c.name}, {"methods", methods}});
  }
  doc["configurations"] = configs;
  fs::create_directories(out);
  std::ofstream(out / "timing.json") << doc.dump(2) << '\n';
}

}  // namespace grf::experiments
