#include "grf/view/recorded_run.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "grf/types.hpp"
#include "grf/view/view_json.hpp"

namespace grf::view {

namespace {

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + std::string(what) + " " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Splits one CSV line into fields (no quoting: the run files have none).
void splitFields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

template <class Int>
bool parseInt(std::string_view f, Int& v) {
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && end == f.data() + f.size();
}

bool parseFinite(std::string_view f, double& v) {
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && end == f.data() + f.size() && std::isfinite(v);
}

}  // namespace

RecordedRun RecordedRun::load(const std::string& dir) {
  RecordedRun run;
  run.scenario_ = loadScenario(dir + "/scenario.yaml", {});
  const Scenario& s = run.scenario_;
  run.robots_ = s.robotCount();
  std::vector<std::uint32_t> group_of;
  for (std::uint32_t g = 0; g < s.groupCount(); ++g) group_of.insert(group_of.end(), s.group_sizes[g], g);

  const std::string mpath = dir + "/metrics.csv";
  run.metrics_csv_ = readFile(mpath, "the metrics file");
  if (run.metrics_csv_.rfind("step,clusters,", 0) != 0) {
    throw std::runtime_error(mpath + ":1: not a metrics.csv (its header must begin with step,clusters,)");
  }

  const std::string tpath = dir + "/trajectory.csv";
  std::ifstream in(tpath);
  if (!in) {
    throw std::runtime_error("cannot read the trajectory " + tpath +
                             " (record one with --trajectory: grf-launch, grf-sim and grf-monitor have it)");
  }
  std::string line;
  std::uint64_t lineno = 1;
  auto fail = [&](const std::string& why) {
    return std::runtime_error(tpath + ":" + std::to_string(lineno) + ": " + why);
  };
  if (!std::getline(in, line)) throw fail("empty file (no header)");
  if (line == "step,id,group,x,y,vx,vy,stale") {
    run.with_stale_ = true;
  } else if (line != "step,id,group,x,y,vx,vy") {
    throw fail("unexpected header '" + line + "' (expected step,id,group,x,y,vx,vy[,stale])");
  }
  const std::size_t columns = run.with_stale_ ? 8 : 7;
  std::vector<std::string_view> f;
  std::uint32_t next_id = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    splitFields(line, f);
    if (f.size() != columns) {
      throw fail("expected " + std::to_string(columns) + " fields, found " + std::to_string(f.size()));
    }
    std::uint64_t step = 0;
    std::uint32_t id = 0, group = 0;
    if (!parseInt(f[0], step)) throw fail("step '" + std::string(f[0]) + "' is not a step number");
    if (!parseInt(f[1], id)) throw fail("id '" + std::string(f[1]) + "' is not a robot id");
    if (!parseInt(f[2], group)) throw fail("group '" + std::string(f[2]) + "' is not a group number");
    if (id != next_id) {
      throw fail("robot " + std::to_string(id) + " where robot " + std::to_string(next_id) +
                 " was expected (each step lists robots 0 to " + std::to_string(run.robots_ - 1) + " in order)");
    }
    if (id == 0) {
      if (!run.steps_.empty() && step <= run.steps_.back()) {
        throw fail("step " + std::to_string(step) + " after step " + std::to_string(run.steps_.back()) +
                   " (steps must increase)");
      }
      run.steps_.push_back(step);
    } else if (step != run.steps_.back()) {
      throw fail("step " + std::to_string(step) + " in the middle of step " + std::to_string(run.steps_.back()));
    }
    if (group != group_of[id]) {
      throw fail("robot " + std::to_string(id) + " is in group " + std::to_string(group_of[id]) +
                 " in scenario.yaml, not " + std::to_string(group));
    }
    for (int k = 0; k < 4; ++k) {
      double v = 0.0;
      if (!parseFinite(f[3 + k], v)) throw fail("'" + std::string(f[3 + k]) + "' is not a finite number");
      run.values_.push_back(static_cast<float>(v));
    }
    if (run.with_stale_) {
      if (f[7] != "0" && f[7] != "1") throw fail("stale must be 0 or 1, not '" + std::string(f[7]) + "'");
      run.stale_.push_back(f[7] == "1" ? 1 : 0);
    }
    next_id = (id + 1) % run.robots_;
  }
  if (run.steps_.empty()) throw fail("no robot rows");
  if (next_id != 0) {
    throw fail("the last step lists " + std::to_string(next_id) + " of " + std::to_string(run.robots_) + " robots");
  }
  run.stride_ = 0;
  for (std::size_t i = 1; i < run.steps_.size(); ++i) {
    const std::uint64_t d = run.steps_[i] - run.steps_[i - 1];
    run.stride_ = run.stride_ == 0 ? d : std::min(run.stride_, d);
  }
  if (run.stride_ == 0) run.stride_ = 1;
  return run;
}

void RecordedRun::appendFrame(std::string& out, std::size_t index) const {
  SwarmState s;
  s.step = steps_[index];
  s.robots.resize(robots_);
  std::vector<bool> stale(with_stale_ ? robots_ : 0);
  const float* v = values_.data() + index * robots_ * 4;
  for (std::uint32_t i = 0; i < robots_; ++i) {
    const std::size_t k = 4 * static_cast<std::size_t>(i);
    s.robots[i].id = i;
    s.robots[i].position = {v[k], v[k + 1]};
    s.robots[i].velocity = {v[k + 2], v[k + 3]};
    if (with_stale_) stale[i] = stale_[index * robots_ + i] != 0;
  }
  appendFrameJson(out, s, with_stale_ ? &stale : nullptr);
}

std::string RecordedRun::framesJson(std::uint64_t from, std::uint32_t count, std::uint64_t stride) const {
  std::string out = "{\"frames\":[";
  bool first = true;
  std::uint32_t n = 0;
  if (stride == 0) stride = 1;
  for (std::uint64_t target = from; n < count && target <= steps_.back(); target += stride) {
    const auto it = std::lower_bound(steps_.begin(), steps_.end(), target);
    if (it == steps_.end()) break;
    if (*it != target) {
      // Skip ahead to the next multiple of the stride that the trajectory may have.
      if (*it > target + stride) target += ((*it - target) / stride - 1) * stride;
      continue;
    }
    if (!first) out += ',';
    first = false;
    appendFrame(out, static_cast<std::size_t>(it - steps_.begin()));
    ++n;
  }
  return out + "]}";
}

}  // namespace grf::view
