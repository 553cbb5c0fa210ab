// The machine's ceiling for the lock-step pattern, without DDS: one "world" process sends one
// datagram to each of N "agent" processes per step over UDP loopback, each agent answers with
// one datagram, and the world starts the next step when all N answers are in. This is the least
// a step of grf-world + N grf-agent processes costs here (two datagrams and one wake-up per agent
// and step); grf-launch's lock-step steps/s are compared with it in scale_bench.sh.
// Usage: grf_lockstep_floor_bench [AGENTS...] (default 10 50 150); env STEPS (default 2000).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kSensingBytes = 400;  // about a Sensing sample with ten neighbours
constexpr std::size_t kCommandBytes = 100;  // about a VelocityCommand sample with its RTPS header

int boundSocket(sockaddr_in& addr) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) {
    std::perror("socket");
    std::exit(1);
  }
  addr = {};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    std::perror("bind");
    std::exit(1);
  }
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  int size = 1 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  return fd;
}

// An agent: answers every datagram with one of its own, until the world's socket closes.
[[noreturn]] void agent(int fd) {
  char in[2048];
  char out[kCommandBytes] = {};
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = recvfrom(fd, in, sizeof in, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) _exit(0);
    std::memcpy(out, in, 8);  // the step number
    sendto(fd, out, sizeof out, 0, reinterpret_cast<sockaddr*>(&from), len);
  }
}

double stepsPerSecond(int agents, int steps) {
  sockaddr_in world_addr{};
  const int world = boundSocket(world_addr);
  std::vector<sockaddr_in> addrs(static_cast<std::size_t>(agents));
  std::vector<pid_t> pids;
  for (auto& a : addrs) {
    const int fd = boundSocket(a);
    const pid_t pid = fork();
    if (pid == 0) agent(fd);
    close(fd);
    pids.push_back(pid);
  }
  char out[kSensingBytes] = {};
  char in[2048];
  const auto run = [&](int count) {
    for (std::uint64_t step = 0; step < static_cast<std::uint64_t>(count); ++step) {
      std::memcpy(out, &step, 8);
      for (const auto& a : addrs) sendto(world, out, sizeof out, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
      for (int got = 0; got < agents;) {
        if (recv(world, in, sizeof in, 0) >= 8) {
          std::uint64_t s = 0;
          std::memcpy(&s, in, 8);
          if (s == step) ++got;
        }
      }
    }
  };
  run(50);  // warm-up: every agent scheduled once
  const auto t0 = std::chrono::steady_clock::now();
  run(steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (pid_t p : pids) kill(p, SIGKILL);
  for (pid_t p : pids) waitpid(p, nullptr, 0);
  close(world);
  return steps / s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {10, 50, 150};
  const char* env = std::getenv("STEPS");
  const int steps = env ? std::atoi(env) : 2000;
  std::printf("agents | steps | raw UDP lock-step steps/s (one datagram each way per agent and step)\n");
  for (int n : sizes) {
    if (n <= 0) {
      std::fprintf(stderr, "agent count must be positive: %d\n", n);
      return 2;
    }
    std::printf("%d | %d | %.0f\n", n, steps, stepsPerSecond(n, steps));
    std::fflush(stdout);
  }
  return 0;
}
