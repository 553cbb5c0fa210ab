#include "grf/checkpoint.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace grf {

namespace {

constexpr const char* kMagic = "grf-checkpoint 1";

void putDouble(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

[[noreturn]] void bad(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": not a grf checkpoint: " + what);
}

double getDouble(const std::string& path, int line, const std::string& token) {
  double v = 0.0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ec != std::errc() || r.ptr != token.data() + token.size()) bad(path, line, "'" + token + "' is not a number");
  return v;
}

std::uint64_t getCount(const std::string& path, int line, const std::string& token) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ec != std::errc() || r.ptr != token.data() + token.size()) bad(path, line, "'" + token + "' is not a count");
  return v;
}

}  // namespace

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  std::string text = std::string(kMagic) + "\nrun_id " + c.run_id + "\nstep " + std::to_string(c.state.step) +
                     "\nrobots " + std::to_string(c.state.robots.size()) + "\n";
  if (!c.messages.empty() && c.messages.size() != c.state.robots.size()) {
    throw std::invalid_argument("writeCheckpoint: " + std::to_string(c.messages.size()) + " messages for " +
                                std::to_string(c.state.robots.size()) + " robots");
  }
  for (std::size_t i = 0; i < c.state.robots.size(); ++i) {
    const RobotState& r = c.state.robots[i];
    text += std::to_string(r.id) + ' ' + std::to_string(r.group) + ' ';
    putDouble(text, r.position.x);
    text += ' ';
    putDouble(text, r.position.y);
    text += ' ';
    putDouble(text, r.velocity.x);
    text += ' ';
    putDouble(text, r.velocity.y);
    if (!c.messages.empty() && !c.messages[i].empty()) {
      text += ' ' + std::to_string(c.messages[i].size());
      for (const double v : c.messages[i]) {
        text += ' ';
        putDouble(text, v);
      }
    }
    text += '\n';
  }
  text += "end\n";
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write checkpoint '" + tmp + "': " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write checkpoint '" + tmp + "': " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename checkpoint '" + tmp + "' to '" + path + "': " + ec.message());
}

std::optional<Checkpoint> readCheckpoint(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read checkpoint '" + path + "'");
  std::string line;
  int n = 0;
  auto next = [&](const char* what) {
    if (!std::getline(in, line)) bad(path, n + 1, std::string("ends before ") + what);
    ++n;
  };
  auto field = [&](const char* key) {
    next(key);
    const std::string prefix = std::string(key) + ' ';
    if (line.rfind(prefix, 0) != 0) bad(path, n, std::string("expected '") + key + " ...'");
    return line.substr(prefix.size());
  };
  next("the header");
  if (line != kMagic) bad(path, n, std::string("expected '") + kMagic + "'");
  Checkpoint c;
  c.run_id = field("run_id");
  c.state.step = getCount(path, n, field("step"));
  const std::uint64_t robots = getCount(path, n, field("robots"));
  if (robots > 1000000) bad(path, n, "too many robots");
  c.state.robots.resize(robots);
  for (std::uint64_t i = 0; i < robots; ++i) {
    next("every robot");
    std::istringstream ls(line);
    std::string t[6];
    for (auto& s : t) {
      if (!(ls >> s)) bad(path, n, "a robot needs: id group x y vx vy");
    }
    RobotState& r = c.state.robots[i];
    r.id = static_cast<std::uint32_t>(getCount(path, n, t[0]));
    if (r.id != i) bad(path, n, "robot ids out of order");
    r.group = static_cast<std::uint32_t>(getCount(path, n, t[1]));
    r.position = {getDouble(path, n, t[2]), getDouble(path, n, t[3])};
    r.velocity = {getDouble(path, n, t[4]), getDouble(path, n, t[5])};
    // A message: its length, then its doubles (none on most lines).
    std::string count_token;
    if (ls >> count_token) {
      const std::uint64_t m = getCount(path, n, count_token);
      if (m == 0 || m > 1000000) bad(path, n, "a message of " + count_token + " doubles");
      c.messages.resize(robots);
      std::vector<double>& msg = c.messages[i];
      msg.resize(m);
      for (double& v : msg) {
        std::string token;
        if (!(ls >> token)) bad(path, n, "a message shorter than its length " + count_token);
        v = getDouble(path, n, token);
      }
      std::string extra;
      if (ls >> extra) bad(path, n, "'" + extra + "' after the robot's message");
    }
  }
  next("'end'");
  if (line != "end") bad(path, n, "expected 'end'");
  return c;
}

}  // namespace grf
