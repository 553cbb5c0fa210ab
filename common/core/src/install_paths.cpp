#include "grf/install_paths.hpp"

#include <cstdlib>
#include <system_error>

#if !defined(GRF_VERSION) || !defined(GRF_SOURCE_PROFILES_DIR) || !defined(GRF_INSTALL_BINDIR) || \
    !defined(GRF_INSTALL_DATADIR)
#error \
    "GRF_VERSION, GRF_SOURCE_PROFILES_DIR, GRF_INSTALL_BINDIR and GRF_INSTALL_DATADIR come from common/CMakeLists.txt"
#endif

namespace grf {

namespace fs = std::filesystem;

const char* version() { return GRF_VERSION; }

std::string versionLine(const std::string& program) { return program + " " + version(); }

fs::path installedDataDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  // <prefix>/<bindir>/NAME, with bindir as installed (normally "bin").
  const fs::path bindir = fs::path(GRF_INSTALL_BINDIR);
  fs::path prefix = exe.parent_path();
  for (auto it = bindir.end(); it != bindir.begin();) {
    --it;
    if (prefix.filename() != *it) return {};
    prefix = prefix.parent_path();
  }
  const fs::path data = prefix / GRF_INSTALL_DATADIR / "grf-swarm";
  return fs::is_directory(data, ec) ? data : fs::path();
}

fs::path fastddsProfileDirectory() {
  std::error_code ec;
  const char* env = std::getenv("GRF_FASTDDS_PROFILES");
  if (env != nullptr && *env != '\0') {
    if (!fs::is_directory(env, ec)) {
      throw InstallPathError(std::string("Fast DDS profile directory '") + env +
                             "' does not exist (from GRF_FASTDDS_PROFILES)");
    }
    return env;
  }
  const fs::path installed = installedDataDirectory();
  if (!installed.empty() && fs::is_directory(installed / "fastdds", ec)) return installed / "fastdds";
  fs::path source = GRF_SOURCE_PROFILES_DIR;
  if (fs::is_directory(source, ec)) return source;
  throw InstallPathError(
      "no Fast DDS profile directory: GRF_FASTDDS_PROFILES is not set, this program is not in an "
      "installed tree (<prefix>/" GRF_INSTALL_BINDIR "/ with <prefix>/" GRF_INSTALL_DATADIR
      "/grf-swarm/fastdds), and the source tree's '" +
      source.string() + "' it was built from does not exist");
}

}  // namespace grf
