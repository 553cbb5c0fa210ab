// One status line on a terminal (progress of a run, of a batch, of a launch): rewritten in
// place at a bounded rate, only when the stream is a terminal, so logs and pipes never see it.
// A log line (the spdlog sink of logging.hpp) erases it first and draws it again after, so the
// two never mix; clear() before printing results, the destructor clears it too.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace grf::app {

class StatusLine {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kDefaultPeriod{250};

  /// Active when `wanted` (no --quiet) and `out` is a terminal; otherwise every call is a no-op.
  explicit StatusLine(bool wanted, std::FILE* out = stderr, Clock::duration period = kDefaultPeriod);
  ~StatusLine();
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  bool active() const { return active_; }
  /// Whether update() would draw now (active, and `period` since the last draw): lets a caller
  /// skip building the text.
  bool due() const;
  /// Draws `text` when due().
  void update(const std::string& text);
  /// Draws `text` now.
  void show(const std::string& text);
  /// Erases the line (it stays erased until the next update or show).
  void clear();

  // For the log sink, with the terminal lock held (status_line.cpp).
  void eraseLocked();
  void redrawLocked();

 private:
  void drawLocked();

  bool active_;
  std::FILE* out_;
  Clock::duration period_;
  Clock::time_point last_{};
  bool drawn_once_ = false;
  std::string text_;
  bool shown_ = false;
};

}  // namespace grf::app
