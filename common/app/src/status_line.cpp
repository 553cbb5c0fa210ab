#include "grf/app/status_line.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include "terminal.hpp"

namespace grf::app {

namespace detail {
std::mutex& terminalMutex() {
  static std::mutex mu;
  return mu;
}
StatusLine*& currentStatusLine() {
  static StatusLine* line = nullptr;
  return line;
}
}  // namespace detail

StatusLine::StatusLine(bool wanted, std::FILE* out, Clock::duration period)
    : active_(wanted && out != nullptr && isatty(fileno(out)) == 1), out_(out), period_(period) {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(detail::terminalMutex());
  detail::currentStatusLine() = this;
}

StatusLine::~StatusLine() {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(detail::terminalMutex());
  eraseLocked();
  if (detail::currentStatusLine() == this) detail::currentStatusLine() = nullptr;
}

bool StatusLine::due() const { return active_ && (!drawn_once_ || Clock::now() - last_ >= period_); }

void StatusLine::update(const std::string& text) {
  if (due()) show(text);
}

void StatusLine::show(const std::string& text) {
  if (!active_) return;
  last_ = Clock::now();
  drawn_once_ = true;
  std::lock_guard<std::mutex> lock(detail::terminalMutex());
  text_ = text;
  drawLocked();
}

void StatusLine::clear() {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(detail::terminalMutex());
  eraseLocked();
  text_.clear();
}

void StatusLine::eraseLocked() {
  if (!shown_) return;
  std::fputs("\r\x1b[K", out_);
  std::fflush(out_);
  shown_ = false;
}

void StatusLine::redrawLocked() {
  if (!text_.empty()) drawLocked();
}

void StatusLine::drawLocked() {
  // Cut to the terminal's width: a wrapped line could not be rewritten in place.
  std::string line = text_;
  winsize ws{};
  if (ioctl(fileno(out_), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 && line.size() >= ws.ws_col)
    line.resize(ws.ws_col - 1u);
  std::fputs("\r", out_);
  std::fputs(line.c_str(), out_);
  std::fputs("\x1b[K", out_);
  std::fflush(out_);
  shown_ = true;
}

}  // namespace grf::app
