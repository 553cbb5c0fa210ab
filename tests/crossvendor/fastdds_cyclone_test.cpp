// Fast DDS against Cyclone DDS over UDP: grf-cyclone-robots (tests/crossvendor/cyclone_robots.c,
// Cyclone DDS, types by idlc) is driven by Fast DDS the way the bridge drives robots: Twist on
// rt/robot_<i>/cmd_vel with ROS 2's default profile, PoseStamped read from rt/robot_<i>/pose with
// the sensor-data profile (grf/dds/ros2.hpp), names from grf/ros_names.hpp.
//
// Nothing here waits a fixed time for something to happen: every step waits for its condition
// (a pose, a match, a position reached, a pose that stopped changing) with a generous deadline.
// Each test uses its own domain (160 + n, or $GRF_TEST_DOMAIN + n), its own robot namespace and
// its own directory under the build tree, which it removes again.

#include "Ros2Types.h"
#include "Ros2TypesPubSubTypes.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "grf/dds/participant.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/robot_interface.hpp"
#include "grf/ros_names.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;
namespace ros2 = grf::dds::ros2;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kTimeout = 30s;  // for any one condition; they take milliseconds when all is well

// An interface other than loopback that is up and takes multicast.
bool hasOutsideInterface() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return true;
  bool found = false;
  for (ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET && (i->ifa_flags & IFF_UP) != 0 &&
        (i->ifa_flags & IFF_LOOPBACK) == 0 && (i->ifa_flags & IFF_MULTICAST) != 0) {
      found = true;
    }
  }
  freeifaddrs(list);
  return found;
}

// Both vendors over UDP. Fast DDS with the project's udp.xml (all interfaces, multicast
// discovery); Cyclone with its defaults, which pick the same outside interface that Fast DDS
// sends its multicast announcements through. Cyclone on `lo` alone never completes discovery with
// a participant that has outside interfaces (it ignores the addresses Fast DDS announces), so
// only a host with nothing but loopback gets Cyclone on `lo` with multicast (cross-vendor.md).
// CYCLONEDDS_URI from the environment wins.
void configureVendors() {
  setenv("GRF_FASTDDS_PROFILES", GRF_FASTDDS_PROFILE_DIR, 0);
  if (!hasOutsideInterface()) {
    setenv("CYCLONEDDS_URI",
           "<General><Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces>"
           "<AllowMulticast>true</AllowMulticast></General>",
           0);
  }
}

std::uint32_t domainFor(int n) {
  const char* base = std::getenv("GRF_TEST_DOMAIN");
  return static_cast<std::uint32_t>((base != nullptr ? std::atoi(base) : 160) + n);
}

// The robots' ROS namespace: unique to this process, so that other runs on the same host and
// domain (other engineers' tests, a stray emulator) never share a topic with this test.
std::string namespaceTemplate() { return "xv" + std::to_string(getpid()) + "_robot_{id}"; }

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A directory of its own under the build tree, removed at the end.
class WorkDir {
 public:
  WorkDir() {
    fs::create_directories(GRF_CROSSVENDOR_WORK);
    std::string tmpl = std::string(GRF_CROSSVENDOR_WORK) + "/" +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".XXXXXX";
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp " + tmpl);
    path_ = tmpl;
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// grf-cyclone-robots as a child process, stdout and stderr into `log`. Killed if still running
// when destroyed.
class Robots {
 public:
  Robots(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    std::vector<std::string> argv_s = {GRF_CYCLONE_ROBOTS, "--namespace", namespaceTemplate()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    argv.reserve(argv_s.size() + 1);
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(rc));
  }
  ~Robots() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Robots(const Robots&) = delete;
  Robots& operator=(const Robots&) = delete;

  void signal(int signo) const { kill(pid_, signo); }
  // The wait status, or -1 if it has not ended before the deadline.
  int wait(std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        return status;
      }
      std::this_thread::sleep_for(10ms);
    }
    return -1;
  }
  std::string log() const { return readFile(log_); }

 private:
  pid_t pid_ = -1;
  fs::path log_;
};

// The Fast DDS side of one robot: a Twist writer and a PoseStamped reader on its ROS topics.
struct RobotLink {
  fdds::DataWriter* cmd = nullptr;
  fdds::DataReader* pose = nullptr;
  std::vector<gm::PoseStamped_> poses;  // every pose taken so far
};

class FastDdsSide {
 public:
  explicit FastDdsSide(std::uint32_t domain) : participant_(options(domain)) {}

  RobotLink& link(std::uint32_t id) {
    auto it = links_.find(id);
    if (it != links_.end()) return it->second;
    grf::RobotParams r;  // <namespace>/pose, <namespace>/cmd_vel
    r.ros_namespace = namespaceTemplate();
    RobotLink l;
    auto* cmd = participant_.topic<gm::Twist_PubSubType>(grf::ros::cmdTopic(r, id).c_str());
    l.cmd = participant_.publisher()->create_datawriter(cmd, ros2::writerQos(ros2::Profile::Default));
    auto* pose = participant_.topic<gm::PoseStamped_PubSubType>(grf::ros::poseTopic(r, id).c_str());
    l.pose = participant_.subscriber()->create_datareader(pose, ros2::readerQos(ros2::Profile::SensorData));
    if (l.cmd == nullptr || l.pose == nullptr)
      throw std::runtime_error("cannot create the endpoints of robot " + std::to_string(id));
    return links_.emplace(id, l).first->second;
  }

  // Takes every pose that arrived for any robot; returns how many.
  std::size_t drain() {
    std::size_t n = 0;
    for (auto& [id, l] : links_) {
      gm::PoseStamped_ m;
      fdds::SampleInfo info;
      while (l.pose->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        l.poses.push_back(m);
        ++n;
      }
    }
    return n;
  }

  void command(std::uint32_t id, double vx, double vy, double wz) {
    gm::Twist_ t;
    ros2::toMsg(grf::BaseCommand{vx, vy, wz}, t);
    ASSERT_TRUE(link(id).cmd->write(&t));
  }

  // Drains poses (waiting for data up to 10 ms at a time), calling `tick` every `period`, until
  // `done` holds or `timeout` passes. Returns whether `done` held.
  bool until(const std::function<bool()>& done, std::chrono::milliseconds period = 20ms,
             const std::function<void()>& tick = {}, std::chrono::seconds timeout = kTimeout) {
    const auto deadline = Clock::now() + timeout;
    auto next_tick = Clock::now();
    while (Clock::now() < deadline) {
      if (tick && Clock::now() >= next_tick) {
        tick();
        next_tick += period;
      }
      drain();
      if (done()) return true;
      for (auto& [id, l] : links_) {
        l.pose->wait_for_unread_message(
            eprosima::fastrtps::Duration_t(0, 10000000u / static_cast<unsigned>(links_.size())));
      }
    }
    drain();
    return done();
  }

  bool cmdMatched(std::uint32_t id) {
    fdds::PublicationMatchedStatus s;
    link(id).cmd->get_publication_matched_status(s);
    return s.current_count > 0;
  }

 private:
  static grf::dds::ParticipantOptions options(std::uint32_t domain) {
    configureVendors();
    grf::dds::ParticipantOptions o;
    o.transport = "udp";
    o.domain = domain;
    o.name = "grf-crossvendor-test";
    return o;
  }
  grf::dds::Participant participant_;
  std::map<std::uint32_t, RobotLink> links_;
};

double x(const gm::PoseStamped_& p) { return p.pose().position().x(); }
double y(const gm::PoseStamped_& p) { return p.pose().position().y(); }
double yaw(const gm::PoseStamped_& p) {
  const auto& q = p.pose().orientation();
  return grf::yawOf(q.x(), q.y(), q.z(), q.w());
}

// The robot has stopped: its last `n` poses are the same.
bool atRest(const RobotLink& l, std::size_t n = 10) {
  if (l.poses.size() < n) return false;
  const auto& last = l.poses.back();
  for (std::size_t i = l.poses.size() - n; i < l.poses.size(); ++i) {
    if (x(l.poses[i]) != x(last) || y(l.poses[i]) != y(last) || yaw(l.poses[i]) != yaw(last)) return false;
  }
  return true;
}

// id -> (x, y) of a CSV written by grf-cyclone-robots ("id,x,y", then one line per robot).
std::map<std::uint32_t, std::pair<double, double>> readPoses(const fs::path& p) {
  std::map<std::uint32_t, std::pair<double, double>> out;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,x,y") << p;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.rfind(',');
    EXPECT_TRUE(a != std::string::npos && b != a) << line;
    if (a == std::string::npos || b == a) continue;
    const auto id = static_cast<std::uint32_t>(std::stoul(line.substr(0, a)));
    out[id] = {std::strtod(line.substr(a + 1, b - a - 1).c_str(), nullptr),
               std::strtod(line.substr(b + 1).c_str(), nullptr)};
  }
  return out;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// The first pose is where the CSV says, bit for bit, in frame "world", stamped with the wall clock,
// heading 0.
void expectInitialPose(const gm::PoseStamped_& p, const char* x_text, const char* y_text) {
  EXPECT_EQ(x(p), std::strtod(x_text, nullptr)) << x_text;
  EXPECT_EQ(y(p), std::strtod(y_text, nullptr)) << y_text;
  EXPECT_EQ(p.pose().position().z(), 0.0);
  EXPECT_EQ(p.pose().orientation().x(), 0.0);
  EXPECT_EQ(p.pose().orientation().y(), 0.0);
  EXPECT_EQ(p.pose().orientation().z(), 0.0);
  EXPECT_EQ(p.pose().orientation().w(), 1.0);
  EXPECT_EQ(p.header().frame_id(), "world");
  const auto now =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch());
  EXPECT_NEAR(static_cast<double>(p.header().stamp().sec()), static_cast<double>(now.count()), 60.0)
      << "the stamp is the wall clock";
  EXPECT_LT(p.header().stamp().nanosec(), 1000000000u);
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// ---- tests ---------------------------------------------------------------------------------------

// Two robots; robot 0 is driven with a world-frame Twist, stopped with a zero Twist; robot 1 gets
// nothing and must stay exactly where it started. Poses reliable (ROS default profile) into a
// best-effort reader.
TEST(CycloneRobots, MoveOnFastDdsTwist) {
  WorkDir dir;
  writeFile(dir / "initial.csv", "# id,x,y\nid,x,y\n0,0.1,-2.5\n1, 3.75 ,0.3333333333333333\n");
  FastDdsSide dds(domainFor(0));
  RobotLink& r0 = dds.link(0);
  RobotLink& r1 = dds.link(1);
  Robots robots(
      {(dir / "initial.csv").string(), "--out", (dir / "final.csv").string(), "--domain", std::to_string(domainFor(0))},
      dir / "robots.log");

  const auto t_start = Clock::now();
  ASSERT_TRUE(dds.until([&] { return !r0.poses.empty() && !r1.poses.empty(); })) << robots.log();
  const double t_first_pose = seconds(Clock::now() - t_start);
  expectInitialPose(r0.poses.front(), "0.1", "-2.5");
  expectInitialPose(r1.poses.front(), "3.75", "0.3333333333333333");
  ASSERT_TRUE(dds.until([&] { return dds.cmdMatched(0); })) << "Cyclone's cmd_vel reader never matched\n"
                                                            << robots.log();

  // Drive robot 0 until it has gone 0.2 m in x.
  const double x0 = x(r0.poses.front()), y0 = y(r0.poses.front());
  const auto t_cmd = Clock::now();
  double t_moved = -1.0;
  const std::size_t before = r0.poses.size();
  ASSERT_TRUE(dds.until(
      [&] {
        if (t_moved < 0 && r0.poses.size() > before && x(r0.poses.back()) != x0)
          t_moved = seconds(Clock::now() - t_cmd);
        return x(r0.poses.back()) >= x0 + 0.2;
      },
      20ms, [&] { dds.command(0, 0.4, -0.2, 0.0); }))
      << robots.log();
  // Stop it, and wait until it is at rest.
  ASSERT_TRUE(dds.until([&] { return atRest(r0); }, 20ms, [&] { dds.command(0, 0.0, 0.0, 0.0); })) << robots.log();

  const gm::PoseStamped_& last = r0.poses.back();
  const double dx = x(last) - x0, dy = y(last) - y0;
  EXPECT_GE(dx, 0.2);
  EXPECT_LT(dx, 5.0);
  EXPECT_NEAR(dy / dx, -0.5, 1e-9) << "moved along the Twist's direction (0.4, -0.2)";
  EXPECT_EQ(yaw(last), 0.0);
  for (const auto& p : r1.poses) {
    ASSERT_EQ(x(p), 3.75);
    ASSERT_EQ(y(p), 0.3333333333333333);
  }

  // SIGTERM: the final poses are written, the exit status is 128 + 15.
  const double t_run = seconds(Clock::now() - t_start);
  robots.signal(SIGTERM);
  const int status = robots.wait(30s);
  ASSERT_NE(status, -1) << "did not stop on SIGTERM\n" << robots.log();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << status << "\n" << robots.log();
  const auto final_poses = readPoses(dir / "final.csv");
  ASSERT_EQ(final_poses.size(), 2u) << readFile(dir / "final.csv");
  EXPECT_EQ(final_poses.at(0).first, x(last));
  EXPECT_EQ(final_poses.at(0).second, y(last));
  EXPECT_EQ(final_poses.at(1).first, 3.75);
  EXPECT_EQ(final_poses.at(1).second, 0.3333333333333333);

  std::printf(
      "first poses after %.3f s; first moved pose %.1f ms after the first Twist; %zu poses of robot 1 in %.2f s "
      "(%.1f Hz)\n%s",
      t_first_pose, t_moved * 1e3, r1.poses.size(), t_run, static_cast<double>(r1.poses.size()) / t_run,
      robots.log().c_str());
}

// Best-effort poses (sensor-data profile) and the watchdog: robot 0 is driven, then the Twists
// stop coming (no zero Twist), and it must come to rest by itself (--cmd-timeout).
TEST(CycloneRobots, BestEffortPosesAndCommandTimeout) {
  WorkDir dir;
  writeFile(dir / "initial.csv", "0,-1.25,4\n");
  FastDdsSide dds(domainFor(1));
  RobotLink& r0 = dds.link(0);
  Robots robots(
      {(dir / "initial.csv").string(), "--domain", std::to_string(domainFor(1)), "--pose-qos", "best-effort",
       "--cmd-timeout", "0.3", "--pose-rate", "100", "--out", (dir / "poses.csv").string(), "--out-period", "0.05"},
      dir / "robots.log");
  ASSERT_TRUE(dds.until([&] { return !r0.poses.empty() && dds.cmdMatched(0); })) << robots.log();
  expectInitialPose(r0.poses.front(), "-1.25", "4");
  ASSERT_TRUE(
      dds.until([&] { return x(r0.poses.back()) <= -1.25 - 0.1; }, 20ms, [&] { dds.command(0, -0.3, 0.3, 0.0); }))
      << robots.log();
  const auto t_last_cmd = Clock::now();
  ASSERT_TRUE(dds.until([&] { return atRest(r0, 20); })) << "still moving without commands\n" << robots.log();
  const double dx = x(r0.poses.back()) + 1.25, dy = y(r0.poses.back()) - 4.0;
  EXPECT_NEAR(dy / dx, -1.0, 1e-9);
  EXPECT_GE(seconds(Clock::now() - t_last_cmd), 0.2) << "stopped before the timeout";
  // --out-period: the file shows the pose at rest while the robots still run.
  const auto at_rest = std::make_pair(x(r0.poses.back()), y(r0.poses.back()));
  ASSERT_TRUE(dds.until([&] {
    if (!fs::exists(dir / "poses.csv")) return false;
    const auto p = readPoses(dir / "poses.csv");
    return p.size() == 1 && p.begin()->second == at_rest;
  })) << readFile(dir / "poses.csv");
  robots.signal(SIGINT);
  const int status = robots.wait(30s);
  EXPECT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << status << robots.log();
  std::printf("%zu best-effort poses\n%s", r0.poses.size(), robots.log().c_str());
}

// --frame body: the Twist's linear part is in the robot's frame. Turn it (angular.z) to some
// heading, then drive it forward: it moves along that heading.
TEST(CycloneRobots, BodyFrameTwist) {
  WorkDir dir;
  writeFile(dir / "initial.csv", "7,0,0\n");
  FastDdsSide dds(domainFor(2));
  RobotLink& r7 = dds.link(7);
  Robots robots({(dir / "initial.csv").string(), "--domain", std::to_string(domainFor(2)), "--frame", "body"},
                dir / "robots.log");
  ASSERT_TRUE(dds.until([&] { return !r7.poses.empty() && dds.cmdMatched(7); })) << robots.log();
  ASSERT_TRUE(dds.until([&] { return yaw(r7.poses.back()) >= 0.6; }, 20ms, [&] { dds.command(7, 0.0, 0.0, 1.5); }))
      << robots.log();
  ASSERT_TRUE(dds.until([&] { return atRest(r7); }, 20ms, [&] { dds.command(7, 0.0, 0.0, 0.0); })) << robots.log();
  const double heading = yaw(r7.poses.back());
  EXPECT_EQ(x(r7.poses.back()), 0.0) << "turning on the spot";
  ASSERT_TRUE(dds.until([&] { return std::hypot(x(r7.poses.back()), y(r7.poses.back())) >= 0.15; }, 20ms,
                        [&] { dds.command(7, 0.3, 0.0, 0.0); }))
      << robots.log();
  ASSERT_TRUE(dds.until([&] { return atRest(r7); }, 20ms, [&] { dds.command(7, 0.0, 0.0, 0.0); })) << robots.log();
  EXPECT_NEAR(std::atan2(y(r7.poses.back()), x(r7.poses.back())), heading, 1e-6) << "forward is along the heading";
  EXPECT_NEAR(yaw(r7.poses.back()), heading, 1e-12);
}

// Bad input: exit status 2 and a message naming what is wrong.
TEST(CycloneRobots, BadInputIsNamed) {
  WorkDir dir;
  struct Case {
    std::string csv;
    std::vector<std::string> options;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"0,1,2\n1,1\n", {}, "initial.csv:2: expected id,x,y, got '1,1'"},
      {"0,1,nan\n", {}, "initial.csv:1: y 'nan' is not a finite number"},
      {"0,1,2\n0,3,4\n", {}, "initial.csv:2: robot 0 is listed twice"},
      {"-3,1,2\n", {}, "initial.csv:1: the id '-3' is not an integer"},
      {"", {}, "initial.csv: no robots"},
      {"0,1,2\n", {"--frame", "map"}, "--frame: 'map' is neither world nor body"},
      {"0,1,2\n", {"--namespace", "robot-{id}"}, "--namespace 'robot-{id}' has a character"},
      {"0,1,2\n", {"--cmd-topic", "3d"}, "--cmd-topic '3d' has a token starting with a digit"},
      {"0,1,2\n", {"--domain", "231"}, "--domain: '231' is not a domain id"},
      {"0,1,2\n", {"--rate", "0"}, "--rate: '0' is not a number > 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    writeFile(dir / "initial.csv", c.csv);
    std::vector<std::string> args = {(dir / "initial.csv").string()};
    args.insert(args.end(), c.options.begin(), c.options.end());
    Robots robots(args, dir / "robots.log");
    const int status = robots.wait(30s);
    ASSERT_NE(status, -1);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
    EXPECT_NE(robots.log().find(c.message), std::string::npos) << robots.log();
  }
  Robots missing({(dir / "absent.csv").string()}, dir / "robots.log");
  const int status = missing.wait(30s);
  EXPECT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 2);
  EXPECT_NE(missing.log().find("cannot read the initial positions"), std::string::npos) << missing.log();
}

}  // namespace
