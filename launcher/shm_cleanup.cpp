#include "shm_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string_view>

namespace grf::launch {

namespace {

constexpr std::string_view kPrefix = "fastrtps_";
constexpr std::string_view kPortPrefix = "fastrtps_port";
constexpr std::string_view kSemPrefix = "sem.";
constexpr std::string_view kMutexSuffix = "_mutex";

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool endsWith(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}
bool allDigits(std::string_view s) {
  return !s.empty() && s.size() <= 6 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
bool allHex(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
}

// The unit a file belongs to: its base name ("fastrtps_<hex>" or "fastrtps_port<N>"), whether it
// is a port, and the port number.
struct Unit {
  std::string base;
  bool port = false;
  std::uint32_t number = 0;
};

std::optional<Unit> unitOf(std::string_view name) {
  if (startsWith(name, kSemPrefix)) {
    name.remove_prefix(kSemPrefix.size());
    if (!startsWith(name, kPortPrefix) || !endsWith(name, kMutexSuffix)) return std::nullopt;
    name.remove_suffix(kMutexSuffix.size());
    const std::string_view digits = name.substr(kPortPrefix.size());
    if (!allDigits(digits)) return std::nullopt;
    return Unit{std::string(name), true, static_cast<std::uint32_t>(std::stoul(std::string(digits)))};
  }
  if (endsWith(name, "_el") || endsWith(name, "_sl")) name.remove_suffix(3);
  if (startsWith(name, kPortPrefix)) {
    const std::string_view digits = name.substr(kPortPrefix.size());
    if (!allDigits(digits)) return std::nullopt;
    return Unit{std::string(name), true, static_cast<std::uint32_t>(std::stoul(std::string(digits)))};
  }
  if (startsWith(name, kPrefix)) {
    const std::string_view id = name.substr(kPrefix.size());
    if (id.size() != 16 || !allHex(id)) return std::nullopt;
    return Unit{std::string(name), false, 0};
  }
  return std::nullopt;
}

}  // namespace

ShmCleaner::ShmCleaner(std::string dir) : dir_(std::move(dir)) {}

bool ShmCleaner::isFastDdsName(const std::string& name) { return unitOf(name).has_value(); }

std::vector<std::string> ShmCleaner::list() const {
  std::vector<std::string> out;
  DIR* d = opendir(dir_.c_str());
  if (!d) return out;
  while (const dirent* e = readdir(d)) {
    std::string name = e->d_name;
    if (isFastDdsName(name)) out.push_back(std::move(name));
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

void ShmCleaner::snapshot() {
  const auto names = list();
  before_ = std::set<std::string>(names.begin(), names.end());
}

std::vector<std::string> ShmCleaner::newFiles() const {
  std::vector<std::string> out;
  for (auto& n : list())
    if (!before_.count(n)) out.push_back(n);
  return out;
}

std::vector<std::string> ShmCleaner::cleanNew(const std::vector<std::uint32_t>& domains) const {
  const auto inDomains = [&](std::uint32_t port) {
    if (domains.empty()) return true;
    for (auto d : domains)
      if (port >= domainFirstPort(d) && port < domainEndPort(d)) return true;
    return false;
  };
  const auto present = list();
  const std::set<std::string> present_set(present.begin(), present.end());
  std::map<std::string, Unit> units;  // units with at least one new file
  for (const auto& n : present) {
    if (before_.count(n)) continue;
    auto u = unitOf(n);
    if (!u) continue;
    if (u->port && !inDomains(u->number)) continue;
    units.emplace(u->base, *u);
  }

  std::vector<std::string> removed;
  for (const auto& [base, unit] : units) {
    std::vector<std::string> files{base, base + "_el"};
    if (unit.port) {
      files.push_back(base + "_sl");
      files.push_back(std::string(kSemPrefix) + base + std::string(kMutexSuffix));
    }
    // Hold every lock file of the unit while removing it: nobody can be taking it meanwhile.
    std::vector<int> held;
    bool in_use = false;
    for (const char* suffix : {"_el", "_sl"}) {
      if (!present_set.count(base + suffix)) continue;
      const std::string path = dir_ + "/" + base + suffix;
      const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) continue;  // gone meanwhile
      if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        close(fd);
        in_use = true;
        break;
      }
      held.push_back(fd);
    }
    if (!in_use) {
      for (const auto& f : files) {
        if (!present_set.count(f)) continue;
        if (unlink((dir_ + "/" + f).c_str()) == 0) removed.push_back(f);
      }
    }
    for (int fd : held) close(fd);
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace grf::launch
