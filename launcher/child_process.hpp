// Child processes of grf-launch: how one is started and how its end is judged.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace grf::launch {

struct ChildSpec {
  std::string name;               // "world", "monitor", "agent-3": names the log and the reports
  std::string exe;                // path of the executable
  std::vector<std::string> args;  // argv[1..]
  std::vector<std::string> env;   // the whole environment, "KEY=VALUE"
  std::string log_path;           // stdout and stderr go here (truncated); empty: inherited
  int nice = 0;                   // added to the launcher's niceness in the child (0: unchanged)
};

// Starts `spec` with fork/exec. In the child, before exec: process group `pgid` (0: a new group
// led by the child), PR_SET_PDEATHSIG(SIGTERM) so it is told to stop if the launcher dies (even
// by SIGKILL), stdin from /dev/null, stdout and stderr to the log, signal mask empty and
// SIGPIPE/SIGINT/SIGTERM at their defaults. Must be called from the thread that lives as long as
// the launcher (the death signal follows the forking thread). Throws std::system_error when the
// log cannot be opened or the exec fails (the child's errno is reported back through a pipe).
pid_t spawnChild(const ChildSpec& spec, pid_t pgid);

// Bit for a signal in a mask of signals sent to a child.
constexpr std::uint32_t signalBit(int sig) { return sig > 0 && sig < 32 ? (1u << sig) : 0u; }

// True when a child ended well: exit 0, or, when the launcher had sent it signals (`sent`, a mask
// of signalBit), the usual answers to those: exit 128+sig or death by one of them.
bool exitIsClean(int wait_status, std::uint32_t sent);

// "exit 0", "exit 3", "killed by SIGKILL", "killed by SIGSEGV (core dumped)".
std::string describeExit(int wait_status);

// "SIGINT", "SIGTERM", ... ("signal 40" for ones without a name).
std::string signalName(int sig);

}  // namespace grf::launch
