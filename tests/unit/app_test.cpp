// The application layer every program shares (common/app): log levels from --log-level and
// $GRF_LOG_LEVEL (an unknown one is an error, not "off"), the stop signals, the status line.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"

namespace {

using grf::app::LogLevelError;
using grf::app::parseLogLevel;
using grf::app::resolveLogLevel;
namespace level = spdlog::level;

std::string messageOf(const std::string& option, const char* env) {
  try {
    resolveLogLevel(option, env);
  } catch (const LogLevelError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LogLevel, KnownNamesAreAccepted) {
  EXPECT_EQ(parseLogLevel("trace"), level::trace);
  EXPECT_EQ(parseLogLevel("debug"), level::debug);
  EXPECT_EQ(parseLogLevel("info"), level::info);
  EXPECT_EQ(parseLogLevel("warn"), level::warn);
  EXPECT_EQ(parseLogLevel("warning"), level::warn);
  EXPECT_EQ(parseLogLevel("error"), level::err);
  EXPECT_EQ(parseLogLevel("err"), level::err);
  EXPECT_EQ(parseLogLevel("critical"), level::critical);
  EXPECT_EQ(parseLogLevel("off"), level::off);
  EXPECT_EQ(resolveLogLevel("debug", nullptr), level::debug);
  EXPECT_EQ(resolveLogLevel("", "warn"), level::warn);
}

TEST(LogLevel, UnknownNamesAreNotOff) {
  for (const char* bad : {"bogus", "INFO", "Info", " info", "info ", "0", "of"}) {
    EXPECT_EQ(parseLogLevel(bad), std::nullopt) << bad;
  }
}

TEST(LogLevel, OptionBeforeEnvironmentBeforeInfo) {
  EXPECT_EQ(resolveLogLevel("", nullptr), level::info);
  EXPECT_EQ(resolveLogLevel("", ""), level::info);  // set but empty: as unset
  EXPECT_EQ(resolveLogLevel("error", "trace"), level::err);
  EXPECT_EQ(resolveLogLevel("trace", "bogus"), level::trace);  // the option wins; the variable is not used
}

TEST(LogLevel, UnknownOptionIsRejectedNamingIt) {
  EXPECT_THROW(resolveLogLevel("bogus", nullptr), LogLevelError);
  EXPECT_EQ(messageOf("bogus", "info"),
            "--log-level: must be one of trace|debug|info|warn|error|critical|off, got 'bogus'");
}

TEST(LogLevel, UnknownEnvironmentValueIsRejectedNamingIt) {
  EXPECT_THROW(resolveLogLevel("", "bogus"), LogLevelError);
  EXPECT_EQ(messageOf("", "verbose"),
            "$GRF_LOG_LEVEL: must be one of trace|debug|info|warn|error|critical|off, got 'verbose'");
}

TEST(LogLevel, SetupLoggingReadsTheEnvironment) {
  ::setenv("GRF_LOG_LEVEL", "bogus", 1);
  EXPECT_THROW(grf::app::setupLogging("grf-app-test"), LogLevelError);
  EXPECT_EQ(grf::app::startLogging("grf-app-test"), 2);  // what a main returns: bad usage
  ::setenv("GRF_LOG_LEVEL", "debug", 1);
  EXPECT_NO_THROW(grf::app::setupLogging("grf-app-test"));
  EXPECT_EQ(spdlog::get_level(), level::debug);
  EXPECT_NO_THROW(grf::app::setupLogging("grf-app-test", "warn"));  // again: replaces the logger
  EXPECT_EQ(spdlog::get_level(), level::warn);
  EXPECT_EQ(spdlog::default_logger()->name(), "grf-app-test");
  ::unsetenv("GRF_LOG_LEVEL");
  EXPECT_NO_THROW(grf::app::setupLogging("grf-app-test"));
  EXPECT_EQ(spdlog::get_level(), level::info);
}

TEST(StopSignals, RaiseSigintSetsTheFlag) {
  EXPECT_EQ(grf::app::exitCode(0), grf::app::stopRequested() ? 128 + grf::app::stopSignal() : 0);
  grf::app::installStopSignals();
  ASSERT_EQ(std::raise(SIGINT), 0);  // handled: the test goes on
  EXPECT_TRUE(grf::app::stopRequested());
  EXPECT_TRUE(grf::app::stopFlag().load());
  EXPECT_EQ(grf::app::stopSignal(), SIGINT);
  EXPECT_EQ(grf::app::exitCode(0), 130);
  EXPECT_EQ(grf::app::exitCode(3), 3);  // an error says more than the stop
  std::raise(SIGTERM);
  EXPECT_EQ(grf::app::stopSignal(), SIGINT);  // the first signal names the stop
  // Ctrl-C ends the rest of this test program again.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

// Everything the status line wrote to `f`.
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  for (int c; (c = std::fgetc(f)) != EOF;) out += static_cast<char>(c);
  return out;
}

TEST(StatusLine, WritesNothingWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    grf::app::StatusLine line(true, f, std::chrono::milliseconds(0));
    EXPECT_FALSE(line.active());
    EXPECT_FALSE(line.due());
    line.update("step 1/10");
    line.show("step 2/10");
    line.clear();
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

// The master side of a pseudo-terminal: what a StatusLine on its slave side drew.
class Pty {
 public:
  Pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return;
    const char* name = ptsname(master_);
    if (name == nullptr) return;
    slave_ = std::fopen(name, "w");
    if (slave_ != nullptr) std::setvbuf(slave_, nullptr, _IONBF, 0);
    fcntl(master_, F_SETFL, O_NONBLOCK);
  }
  ~Pty() {
    if (slave_ != nullptr) std::fclose(slave_);
    if (master_ >= 0) close(master_);
  }
  std::FILE* slave() const { return slave_; }
  // What arrived until nothing more came for 100 ms (the kernel hands pty output over
  // asynchronously).
  std::string read() const {
    std::string out;
    char buf[256];
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, 100) > 0) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
  }

 private:
  int master_ = -1;
  std::FILE* slave_ = nullptr;
};

TEST(StatusLine, OnATerminalRewritesOneLineAtABoundedRate) {
  Pty pty;
  if (pty.slave() == nullptr) GTEST_SKIP() << "no pseudo-terminal here";
  {
    grf::app::StatusLine line(true, pty.slave(), std::chrono::hours(1));
    ASSERT_TRUE(line.active());
    EXPECT_TRUE(line.due());
    line.update("step 1/10");
    EXPECT_FALSE(line.due());
    line.update("step 2/10");  // within the period: not drawn
    EXPECT_EQ(pty.read(), "\rstep 1/10\x1b[K");
    line.show("step 3/10");  // drawn whatever the period
    EXPECT_EQ(pty.read(), "\rstep 3/10\x1b[K");
    line.clear();
    EXPECT_EQ(pty.read(), "\r\x1b[K");
    line.clear();  // nothing left to erase
  }
  EXPECT_EQ(pty.read(), "");
  grf::app::StatusLine quiet(false, pty.slave());  // --quiet
  EXPECT_FALSE(quiet.active());
  quiet.show("step 4/10");
  EXPECT_EQ(pty.read(), "");
}

TEST(StatusLine, LogLinesEraseItAndDrawItAgain) {
  Pty pty;
  if (pty.slave() == nullptr) GTEST_SKIP() << "no pseudo-terminal here";
  ASSERT_NO_THROW(grf::app::setupLogging("grf-app-test", "info"));
  grf::app::StatusLine line(true, pty.slave(), std::chrono::hours(1));
  line.show("step 5/10");
  pty.read();
  spdlog::info("a log line");  // to stderr, wherever that is; the status line is on the pty
  EXPECT_EQ(pty.read(), "\r\x1b[K\rstep 5/10\x1b[K");
  line.clear();
  pty.read();
  spdlog::info("another");  // nothing shown: nothing to erase
  EXPECT_EQ(pty.read(), "");
}

}  // namespace
