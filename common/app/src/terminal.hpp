// The terminal shared by the status line and the log sink (internal to grf_app): one lock for
// both, and the status line currently shown, so a log line can erase it and draw it again.
#pragma once

#include <mutex>

namespace grf::app {
class StatusLine;
}

namespace grf::app::detail {

std::mutex& terminalMutex();
/// The active status line, or nullptr; read and written with terminalMutex() held.
StatusLine*& currentStatusLine();

}  // namespace grf::app::detail
