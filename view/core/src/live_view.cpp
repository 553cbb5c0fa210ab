#include "grf/view/live_view.hpp"

#include <iterator>
#include <utility>

#include <fmt/format.h>

#include "grf/run_output.hpp"
#include "grf/view/view_json.hpp"

namespace grf::view {

LiveView::LiveView(LiveViewSettings settings) : settings_(settings) {}

void LiveView::setScene(std::string scene_json, std::uint32_t groups) {
  std::lock_guard<std::mutex> lock(mu_);
  scene_ = std::move(scene_json);
  groups_ = groups;
}

void LiveView::onFrame(const SwarmState& s, const SwarmMetrics& m, const std::vector<bool>* stale,
                       Clock::time_point now) {
  std::string row;
  appendMetricsCsvRow(row, m, groups_);  // outside the lock: the viewers' threads wait less
  std::lock_guard<std::mutex> lock(mu_);
  ++counters_.frames_offered;
  ++recorded_;
  history_.push_back(std::move(row));
  while (history_.size() > settings_.history_rows) history_.pop_front();
  // Copies into buffers that stop growing after the first frame: no allocation per step.
  pending_state_.step = s.step;
  pending_state_.robots.assign(s.robots.begin(), s.robots.end());
  pending_metrics_ = m;
  if (stale) {
    pending_stale_.assign(stale->begin(), stale->end());
  } else {
    pending_stale_.clear();
  }
  pending_ = true;
  any_frame_ = true;
  if (!last_encoded_ || now - *last_encoded_ >= settings_.frame_period) encodePendingLocked(now);
}

void LiveView::flush(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_ && (!last_encoded_ || now - *last_encoded_ >= settings_.frame_period)) encodePendingLocked(now);
}

void LiveView::encodePendingLocked(Clock::time_point now) {
  frame_json_.clear();
  appendFrameJson(frame_json_, pending_state_, pending_stale_.empty() ? nullptr : &pending_stale_);
  metrics_json_.clear();
  appendMetricsJson(metrics_json_, pending_metrics_);
  ++frame_seq_;
  frame_event_ = fmt::format("id: {}\nevent: frame\ndata: {{\"frame\":{},\"metrics\":{}}}\n\n", frame_seq_, frame_json_,
                             metrics_json_);
  pending_ = false;
  last_encoded_ = now;
  ++counters_.frames_encoded;
  cv_.notify_all();
}

void LiveView::onAgents(const std::vector<AgentHealth>& agents, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  agents_ = agents;
  if (!last_agents_ || now - *last_agents_ >= settings_.agents_period) encodeAgentsLocked(now);
}

void LiveView::onControl(const ControlView& c, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (c == control_) return;
  control_ = c;
  encodeAgentsLocked(now);
}

void LiveView::encodeAgentsLocked(Clock::time_point now) {
  ++agents_seq_;
  agents_event_ = fmt::format("event: agents\ndata: {{\"agents\":{},\"control\":{},\"run\":{}}}\n\n",
                              agentsJsonLocked(now), controlJsonLocked(), runJsonLocked());
  last_agents_ = now;
  cv_.notify_all();
}

std::string LiveView::agentsJsonLocked(Clock::time_point now) const {
  std::string out = "[";
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentHealth& a = agents_[i];
    if (i) out += ',';
    fmt::format_to(std::back_inserter(out), "{{\"id\":{},\"group\":{},\"state\":\"{}\"", a.id, a.group,
                   a.heard ? agentStateName(a.state) : "unknown");
    if (a.heard) {
      fmt::format_to(std::back_inserter(out),
                     ",\"last_step\":{},\"sampler_mean_us\":{:.2f},\"sampler_max_us\":{:.2f},\"rejected\":{},"
                     "\"heard_s\":{:.2f}}}",
                     a.last_step, a.sampler_mean_us, a.sampler_max_us, a.rejected,
                     std::chrono::duration<double>(now - a.heard_at).count());
    } else {
      out += ",\"last_step\":null,\"sampler_mean_us\":null,\"sampler_max_us\":null,\"rejected\":0,\"heard_s\":null}";
    }
  }
  return out + "]";
}

std::string LiveView::controlJsonLocked() const {
  std::string out = fmt::format("{{\"enabled\":{},\"paused\":{},\"paused_step\":{},\"halted\":[", control_.enabled,
                                control_.paused, control_.paused_step);
  for (std::size_t i = 0; i < control_.halted.size(); ++i) {
    fmt::format_to(std::back_inserter(out), "{}{}", i ? "," : "", control_.halted[i]);
  }
  out += "],\"actions\":[";
  for (std::size_t i = 0; i < control_.actions.size(); ++i) {
    if (i) out += ',';
    appendJsonString(out, control_.actions[i]);
  }
  return out + "]}";
}

void LiveView::end(std::uint64_t step) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_) encodePendingLocked(Clock::now());
  ended_at_ = step;
  cv_.notify_all();
}

void LiveView::close() {
  std::lock_guard<std::mutex> lock(mu_);
  closed_ = true;
  cv_.notify_all();
}

std::string LiveView::stateJson(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_) encodePendingLocked(now);  // what is known now, not what was last due
  return fmt::format(
      "{{\"kind\":\"live\",\"scene\":{},\"frame\":{},\"metrics\":{},\"agents\":{},\"control\":{},\"run\":{}}}", scene_,
      frame_json_, metrics_json_, agentsJsonLocked(now), controlJsonLocked(), runJsonLocked());
}

std::string LiveView::runJsonLocked() const {
  return fmt::format("{{\"ended\":{},\"recorded\":{},\"viewers\":{},\"max_viewers\":{}}}", ended_at_.has_value(),
                     recorded_, viewers_, settings_.max_viewers);
}

std::string LiveView::metricsCsv() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::string out = metricsCsvHeader(groups_);
  std::size_t size = out.size();
  for (const std::string& row : history_) size += row.size();
  out.reserve(size);
  for (const std::string& row : history_) out += row;
  return out;
}

bool LiveView::nextEvents(Cursor& cursor, std::string& out, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  auto news = [&] { return closed_ || ended_at_ || (frame_seq_ > cursor.frame) || (agents_seq_ > cursor.agents); };
  cv_.wait_for(lock, timeout, news);
  if (closed_) return false;
  if (frame_seq_ > cursor.frame) {
    out += frame_event_;
    cursor.frame = frame_seq_;
  }
  if (agents_seq_ > cursor.agents) {
    out += agents_event_;
    cursor.agents = agents_seq_;
  }
  if (ended_at_ && !cursor.end_sent) {
    fmt::format_to(std::back_inserter(out), "event: end\ndata: {{\"step\":{}}}\n\n", *ended_at_);
    cursor.end_sent = true;
    return false;
  }
  return true;
}

bool LiveView::tryOpenViewer() {
  std::lock_guard<std::mutex> lock(mu_);
  if (viewers_ >= settings_.max_viewers) {
    ++counters_.viewers_refused;
    return false;
  }
  ++viewers_;
  return true;
}

void LiveView::closeViewer() {
  std::lock_guard<std::mutex> lock(mu_);
  if (viewers_ > 0) --viewers_;
}

unsigned LiveView::viewers() const {
  std::lock_guard<std::mutex> lock(mu_);
  return viewers_;
}

LiveViewCounters LiveView::counters() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counters_;
}

}  // namespace grf::view
