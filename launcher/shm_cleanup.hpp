// Fast DDS shared-memory files left by a run's processes (notes/fastdds-2.9.md: after a kill -9
// the segments stay in /dev/shm).
//
// Fast DDS 2.9 on Linux keeps, in /dev/shm:
//   fastrtps_<16 hex>            a participant's segment, with fastrtps_<16 hex>_el: a lock file
//                                its owner holds (flock, exclusive) while it lives;
//   fastrtps_port<N>             a port (N follows the RTPS port mapping: 7400 + 250 * domain + ..),
//                                with fastrtps_port<N>_el (unicast, one listener) or _sl
//                                (multicast, shared) lock files and sem.fastrtps_port<N>_mutex.
// A process that exits cleanly removes its files; one that is killed leaves them. `fastdds shm
// clean` (a python tool) removes every unit whose lock file nobody holds. This does the same for
// the files that appeared during one run only, and for ports only in that run's domain: a shared
// (_sl) port lock is not always held by its live users, so a port of another domain, in use by
// another run, is never touched.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace grf::launch {

class ShmCleaner {
 public:
  explicit ShmCleaner(std::string dir = "/dev/shm");

  // Records the Fast DDS files present now: they are not the run's.
  void snapshot();

  // Fast DDS files present now that were not at snapshot() (names only).
  std::vector<std::string> newFiles() const;

  // Removes the run's files whose owners are gone: each unit (segment or port with its lock files
  // and mutex) with at least one file new since snapshot(), none of its lock files held, and for a
  // port, its number in the range of one of `domains` (any port when empty). Returns the names.
  std::vector<std::string> cleanNew(const std::vector<std::uint32_t>& domains) const;

  // True for the names Fast DDS uses in /dev/shm.
  static bool isFastDdsName(const std::string& name);

 private:
  std::vector<std::string> list() const;
  std::string dir_;
  std::set<std::string> before_;
};

// The range [first, last) of RTPS ports of a DDS domain with the standard port mapping.
constexpr std::uint32_t domainFirstPort(std::uint32_t domain) { return 7400 + 250 * domain; }
constexpr std::uint32_t domainEndPort(std::uint32_t domain) { return 7400 + 250 * (domain + 1); }

}  // namespace grf::launch
