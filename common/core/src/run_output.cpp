// Run outputs (architecture.md, "Outputs of a run"): metrics.csv, trajectory.csv,
// summary.json and an SVG snapshot.
#include "grf/run_output.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

namespace grf {

namespace {

// Longest shortest-round-trip double ("-2.2250738585072014e-308") is 24 characters.
constexpr std::size_t kMaxDoubleChars = 32;
constexpr std::size_t kMaxIntChars = 24;

char* putDouble(char* p, double v) {
  const auto r = std::to_chars(p, p + kMaxDoubleChars, v);
  return r.ptr;
}

template <class Int>
char* putInt(char* p, Int v) {
  const auto r = std::to_chars(p, p + kMaxIntChars, v);
  return r.ptr;
}

std::FILE* openForWriting(const std::string& path, const char* what) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    throw std::runtime_error(std::string("cannot open ") + what + " '" + path +
                             "' for writing: " + std::strerror(errno));
  }
  return f;
}

void writeAll(std::FILE* f, const char* data, std::size_t size, const std::string& path) {
  if (size != 0 && std::fwrite(data, 1, size, f) != size) {
    throw std::runtime_error("cannot write to '" + path + "': " + std::strerror(errno));
  }
}

void appendDouble(std::string& s, double v) {
  char buf[kMaxDoubleChars];
  s.append(buf, putDouble(buf, v));
}

template <class Int>
void appendInt(std::string& s, Int v) {
  char buf[kMaxIntChars];
  s.append(buf, putInt(buf, v));
}

// Escapes text for SVG/XML character data and attribute values.
std::string xmlEscape(std::string_view in) {
  std::string out;
  out.reserve(in.size());
  for (char c : in) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string formatDouble(double v) {
  char buf[kMaxDoubleChars];
  return std::string(buf, putDouble(buf, v));
}

// ---------------------------------------------------------------- metrics.csv

std::string metricsCsvHeader(std::uint32_t groups) {
  std::string header = "step,clusters,cohesion,velocity_error,collisions";
  for (const char* name : {"clusters_g", "cohesion_g", "velocity_error_g"}) {
    for (std::uint32_t g = 0; g < groups; ++g) {
      header += ',';
      header += name;
      appendInt(header, g);
    }
  }
  header += '\n';
  return header;
}

void appendMetricsCsvRow(std::string& s, const SwarmMetrics& m, std::uint32_t groups) {
  appendInt(s, m.step);
  s += ',';
  appendInt(s, m.clusters);
  s += ',';
  appendDouble(s, m.cohesion);
  s += ',';
  appendDouble(s, m.velocity_error);
  s += ',';
  appendInt(s, m.collisions);
  // Per-group columns; a value missing from `m` leaves its field empty (rows stay rectangular).
  for (std::uint32_t g = 0; g < groups; ++g) {
    s += ',';
    if (g < m.group_clusters.size()) appendInt(s, m.group_clusters[g]);
  }
  for (std::uint32_t g = 0; g < groups; ++g) {
    s += ',';
    if (g < m.group_cohesion.size()) appendDouble(s, m.group_cohesion[g]);
  }
  for (std::uint32_t g = 0; g < groups; ++g) {
    s += ',';
    if (g < m.group_velocity_error.size()) appendDouble(s, m.group_velocity_error[g]);
  }
  s += '\n';
}

MetricsCsvWriter::MetricsCsvWriter(const std::string& path, std::uint32_t groups)
    : f_(openForWriting(path, "metrics file")), groups_(groups), path_(path) {
  const std::string header = metricsCsvHeader(groups_);
  try {
    writeAll(f_, header.data(), header.size(), path_);
  } catch (...) {
    std::fclose(f_);
    throw;
  }
}

MetricsCsvWriter::~MetricsCsvWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void MetricsCsvWriter::write(const SwarmMetrics& m) {
  std::string& s = row_;
  s.clear();
  appendMetricsCsvRow(s, m, groups_);
  writeAll(f_, s.data(), s.size(), path_);
}

void MetricsCsvWriter::flush() { std::fflush(f_); }

// ------------------------------------------------------------- trajectory.csv

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path, bool with_stale)
    : f_(openForWriting(path, "trajectory file")), with_stale_(with_stale), path_(path) {
  const std::string_view header = with_stale ? "step,id,group,x,y,vx,vy,stale\n" : "step,id,group,x,y,vx,vy\n";
  try {
    writeAll(f_, header.data(), header.size(), path_);
  } catch (...) {
    std::fclose(f_);
    throw;
  }
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void TrajectoryCsvWriter::write(const SwarmState& s, const std::vector<bool>* stale) {
  // Worst case per row: step, id, group, four doubles, seven commas, the flag and a newline.
  constexpr std::size_t kRowMax = 3 * kMaxIntChars + 4 * kMaxDoubleChars + 10;
  const std::size_t need = s.robots.size() * kRowMax;
  if (line_.size() < need) line_.resize(need);  // grows once; reused every step after

  char step_text[kMaxIntChars];
  const std::size_t step_len = static_cast<std::size_t>(putInt(step_text, s.step) - step_text);

  char* const begin = line_.data();
  char* p = begin;
  for (const RobotState& r : s.robots) {
    std::memcpy(p, step_text, step_len);
    p += step_len;
    *p++ = ',';
    p = putInt(p, r.id);
    *p++ = ',';
    p = putInt(p, r.group);
    *p++ = ',';
    p = putDouble(p, r.position.x);
    *p++ = ',';
    p = putDouble(p, r.position.y);
    *p++ = ',';
    p = putDouble(p, r.velocity.x);
    *p++ = ',';
    p = putDouble(p, r.velocity.y);
    if (with_stale_) {
      *p++ = ',';
      *p++ = stale != nullptr && r.id < stale->size() && (*stale)[r.id] ? '1' : '0';
    }
    *p++ = '\n';
  }
  writeAll(f_, begin, static_cast<std::size_t>(p - begin), path_);
}

void TrajectoryCsvWriter::flush() { std::fflush(f_); }

// --------------------------------------------------------------- summary.json

void writeSummaryJson(const std::string& path, const RunSummary& s) {
  using Json = nlohmann::ordered_json;
  const auto optional = [](const std::optional<std::uint64_t>& v) { return v ? Json(*v) : Json(nullptr); };
  Json j;
  j["scenario"] = s.scenario;
  j["seed"] = s.seed;
  j["steps"] = s.steps;
  j["robots"] = s.robots;
  j["groups"] = s.groups;
  j["min_clusters"] = s.min_clusters;
  j["first_step_at_min"] = optional(s.first_step_at_min);
  j["first_step_at_groups"] = optional(s.first_step_at_groups);
  j["final"] = Json{{"clusters", s.final_metrics.clusters},
                    {"cohesion", s.final_metrics.cohesion},
                    {"velocity_error", s.final_metrics.velocity_error},
                    {"collisions", s.final_metrics.collisions}};
  j["wall_s"] = s.wall_s;
  j["robot_steps_per_s"] = s.robot_steps_per_s;
  j["interrupted"] = s.interrupted;
  j["controller"] = s.controller;
  if (s.recording) {
    j["recorded"] = Json{{"first_step", s.recording->first_step},
                         {"missing_poses", s.recording->missing_poses},
                         {"stale_steps", s.recording->stale_steps},
                         {"rejected_samples", s.recording->rejected_samples}};
  }

  // Invalid UTF-8 in a name is replaced rather than thrown on: the run's results matter more.
  const std::string text = j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  std::FILE* f = openForWriting(path, "summary file");
  try {
    writeAll(f, text.data(), text.size(), path);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  if (std::fclose(f) != 0) {
    throw std::runtime_error("cannot write to '" + path + "': " + std::strerror(errno));
  }
}

RunSummary readSummaryJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open summary file '" + path + "': " + std::strerror(errno));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    RunSummary s;
    const auto optional = [&](const char* key) -> std::optional<std::uint64_t> {
      if (!j.contains(key) || j[key].is_null()) return std::nullopt;
      return j[key].get<std::uint64_t>();
    };
    s.scenario = j.at("scenario").get<std::string>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.steps = j.at("steps").get<std::uint64_t>();
    s.robots = j.at("robots").get<std::uint32_t>();
    s.groups = j.at("groups").get<std::uint32_t>();
    s.min_clusters = j.at("min_clusters").get<int>();
    s.first_step_at_min = optional("first_step_at_min");
    s.first_step_at_groups = optional("first_step_at_groups");
    const auto& f = j.at("final");
    s.final_metrics.clusters = f.at("clusters").get<int>();
    s.final_metrics.cohesion = f.at("cohesion").get<double>();
    s.final_metrics.velocity_error = f.at("velocity_error").get<double>();
    s.final_metrics.collisions = f.at("collisions").get<int>();
    s.wall_s = j.at("wall_s").get<double>();
    s.robot_steps_per_s = j.at("robot_steps_per_s").get<double>();
    s.interrupted = j.at("interrupted").get<bool>();
    s.controller = j.at("controller").get<std::string>();
    if (j.contains("recorded")) {
      const auto& r = j["recorded"];
      s.recording = RunSummary::Recording{
          r.at("first_step").get<std::uint64_t>(), r.at("missing_poses").get<std::uint64_t>(),
          r.at("stale_steps").get<std::uint64_t>(), r.at("rejected_samples").get<std::uint64_t>()};
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("summary file '" + path + "': " + e.what());
  }
}

// ---------------------------------------------------------------- snapshot.svg

void writeSnapshotSvg(const std::string& path, const SwarmState& s, const Scenario& scenario) {
  // Twelve distinct colours (a qualitative palette); group g uses palette[g % 12].
  static constexpr std::array<const char*, 12> kPalette = {"#e6194b", "#3cb44b", "#4363d8", "#f58231",
                                                           "#911eb4", "#42d4f4", "#f032e6", "#bfef45",
                                                           "#469990", "#9a6324", "#800000", "#000075"};

  const double w = scenario.arena_half_width;
  const double margin = 0.05 * w;
  const double caption_h = 0.08 * w;
  const double stroke = 0.004 * w;
  const double radius = scenario.metrics.robot_radius;
  const double view_w = 2.0 * (w + margin);
  const double view_h = view_w + caption_h;
  // World (x, y) maps to SVG (x, -y): y axis up. The caption sits below the arena.
  const auto X = [](double x) { return formatDouble(x); };
  const auto Y = [](double y) { return formatDouble(-y); };

  std::string out;
  out.reserve(4096 + s.robots.size() * 96);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"";
  appendDouble(out, std::round(800.0 * view_h / view_w));
  out += "\" viewBox=\"" + X(-w - margin) + ' ' + formatDouble(-w - margin) + ' ' + formatDouble(view_w) + ' ' +
         formatDouble(view_h) + "\">\n";
  out += "<rect x=\"" + X(-w - margin) + "\" y=\"" + formatDouble(-w - margin) + "\" width=\"" + formatDouble(view_w) +
         "\" height=\"" + formatDouble(view_h) + "\" fill=\"white\"/>\n";
  // Arena square.
  out += "<rect x=\"" + X(-w) + "\" y=\"" + Y(w) + "\" width=\"" + formatDouble(2.0 * w) + "\" height=\"" +
         formatDouble(2.0 * w) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"" + formatDouble(2.0 * stroke) +
         "\"/>\n";
  // Scenario obstacles (the walls are the arena square). Circles are drawn as <ellipse> so
  // that the <circle> elements are exactly the robots.
  out += "<g fill=\"#888888\" stroke=\"#444444\" stroke-width=\"" + formatDouble(2.0 * stroke) +
         "\" stroke-linecap=\"round\">\n";
  for (const Segment& seg : scenario.obstacles.segments) {
    out += "<line x1=\"" + X(seg.a.x) + "\" y1=\"" + Y(seg.a.y) + "\" x2=\"" + X(seg.b.x) + "\" y2=\"" + Y(seg.b.y) +
           "\"/>\n";
  }
  for (const Circle& c : scenario.obstacles.circles) {
    out += "<ellipse cx=\"" + X(c.centre.x) + "\" cy=\"" + Y(c.centre.y) + "\" rx=\"" + formatDouble(c.radius) +
           "\" ry=\"" + formatDouble(c.radius) + "\"/>\n";
  }
  out += "</g>\n";
  // Robots.
  out += "<g stroke=\"black\" stroke-width=\"" + formatDouble(0.5 * stroke) + "\">\n";
  for (const RobotState& r : s.robots) {
    out += "<circle cx=\"";
    out += X(r.position.x);
    out += "\" cy=\"";
    out += Y(r.position.y);
    out += "\" r=\"";
    appendDouble(out, radius);
    out += "\" fill=\"";
    out += kPalette[r.group % kPalette.size()];
    out += "\"/>\n";
  }
  out += "</g>\n";
  // Caption.
  out += "<text x=\"" + X(-w) + "\" y=\"" + formatDouble(w + margin + 0.7 * caption_h) +
         "\" font-family=\"sans-serif\" font-size=\"" + formatDouble(0.6 * caption_h) + "\">" +
         xmlEscape(scenario.name) + ", step ";
  appendInt(out, s.step);
  out += "</text>\n</svg>\n";

  std::FILE* f = openForWriting(path, "snapshot file");
  try {
    writeAll(f, out.data(), out.size(), path);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  if (std::fclose(f) != 0) {
    throw std::runtime_error("cannot write to '" + path + "': " + std::strerror(errno));
  }
}

}  // namespace grf
