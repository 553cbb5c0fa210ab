#pragma once
// Where an installed or a built grf-swarm finds its data, and its version: one answer for every
// executable (the processes' Fast DDS profiles, the launcher's Discovery Server profile).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace grf {

/// The project's version (CMake's project version), e.g. "0.1.0".
const char* version();
/// "NAME VERSION": what every executable's --version prints.
std::string versionLine(const std::string& program);

class InstallPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folder of the Fast DDS XML profiles (deploy/fastdds in the source tree), looked up as:
///   1. $GRF_FASTDDS_PROFILES, when set (an error if it is not a folder);
///   2. <prefix>/share/grf-swarm/fastdds, when the running executable is <prefix>/bin/NAME
///      (an installed tree or package);
///   3. the source tree's deploy/fastdds, compiled in (a build tree).
/// Throws InstallPathError naming every place looked at when none exists.
std::filesystem::path fastddsProfileDirectory();

/// The installed data folder next to the running executable (<prefix>/share/grf-swarm when it
/// is <prefix>/bin/NAME), or an empty path when it does not run from an installed tree.
std::filesystem::path installedDataDirectory();

}  // namespace grf
