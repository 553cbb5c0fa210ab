#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace grf::launch {

namespace {

// Only async-signal-safe calls between fork and exec: write the errno to the pipe and leave.
[[noreturn]] void childFail(int report_fd, int err) {
  ssize_t ignored = write(report_fd, &err, sizeof err);
  (void)ignored;
  _exit(127);
}

void closeFd(int fd) {
  if (fd >= 0) close(fd);
}

}  // namespace

pid_t spawnChild(const ChildSpec& spec, pid_t pgid) {
  // Everything the child needs is built before fork: after it only raw system calls run.
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(spec.exe.c_str()));
  for (const auto& a : spec.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const auto& e : spec.env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  int log_fd = -1;
  if (!spec.log_path.empty()) {
    log_fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::system_error(errno, std::generic_category(), "cannot open " + spec.log_path);
  }
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  int report[2];
  if (null_fd < 0 || pipe2(report, O_CLOEXEC) != 0) {
    const int err = errno;
    closeFd(log_fd);
    closeFd(null_fd);
    throw std::system_error(err, std::generic_category(), "cannot prepare " + spec.name);
  }
  const pid_t parent = getpid();

  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    closeFd(log_fd);
    closeFd(null_fd);
    closeFd(report[0]);
    closeFd(report[1]);
    throw std::system_error(err, std::generic_category(), "fork for " + spec.name);
  }
  if (pid == 0) {
    close(report[0]);
    if (setpgid(0, pgid) != 0) childFail(report[1], errno);
    // Told to stop when the launcher dies; if it already died before this line, stop now.
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) childFail(report[1], errno);
    if (spec.nice != 0) {
      errno = 0;
      if (nice(spec.nice) == -1 && errno != 0) childFail(report[1], errno);
    }
    if (getppid() != parent) _exit(128 + SIGTERM);
    if (dup2(null_fd, STDIN_FILENO) < 0) childFail(report[1], errno);
    if (log_fd >= 0 && (dup2(log_fd, STDOUT_FILENO) < 0 || dup2(log_fd, STDERR_FILENO) < 0))
      childFail(report[1], errno);
    // Dispositions set to "ignore" survive exec (a shell starting us with & ignores SIGINT):
    // the children must answer the signals the launcher forwards.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD}) signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execve(spec.exe.c_str(), argv.data(), envp.data());
    childFail(report[1], errno);
  }

  // Parent. Set the group here too: whichever of parent and child runs first, it is set before
  // the launcher signals anyone (EACCES once the child has exec'd is fine: the child did it).
  setpgid(pid, pgid == 0 ? pid : pgid);
  closeFd(log_fd);
  closeFd(null_fd);
  close(report[1]);
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(report[0], &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof child_errno)) {
    int status = 0;
    waitpid(pid, &status, 0);
    throw std::system_error(child_errno, std::generic_category(), "cannot start " + spec.name + " (" + spec.exe + ")");
  }
  return pid;
}

bool exitIsClean(int wait_status, std::uint32_t sent) {
  if (WIFEXITED(wait_status)) {
    const int code = WEXITSTATUS(wait_status);
    if (code == 0) return true;
    return code > 128 && (sent & signalBit(code - 128)) != 0;
  }
  if (WIFSIGNALED(wait_status)) return (sent & signalBit(WTERMSIG(wait_status))) != 0;
  return false;
}

std::string signalName(int sig) {
  switch (sig) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGQUIT: return "SIGQUIT";
    case SIGILL: return "SIGILL";
    case SIGTRAP: return "SIGTRAP";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGKILL: return "SIGKILL";
    case SIGUSR1: return "SIGUSR1";
    case SIGSEGV: return "SIGSEGV";
    case SIGUSR2: return "SIGUSR2";
    case SIGPIPE: return "SIGPIPE";
    case SIGALRM: return "SIGALRM";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(sig);
  }
}

std::string describeExit(int wait_status) {
  if (WIFEXITED(wait_status)) return "exit " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status))
    return "killed by " + signalName(WTERMSIG(wait_status)) + (WCOREDUMP(wait_status) ? " (core dumped)" : "");
  return "status " + std::to_string(wait_status);
}

}  // namespace grf::launch
