// Follows a file another process appends to (a child's log, the monitor's metrics.csv), one
// complete line at a time.
#pragma once

#include <algorithm>
#include <fstream>
#include <string>
#include <string_view>

namespace grf::launch {

class LineTail {
 public:
  explicit LineTail(std::string path) : path_(std::move(path)) {}

  // Calls on_line(std::string_view) for every complete line appended since the last call (without
  // its '\n'; a line still being written waits for the next call). A file that shrank (rewritten)
  // is read again from its start. Reads at most max_bytes per call. Returns true if anything new.
  template <class F>
  bool poll(F&& on_line, std::size_t max_bytes = std::size_t{1} << 20) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return false;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return false;
    if (size < offset_) {
      offset_ = 0;
      partial_.clear();
    }
    if (size == offset_) return false;
    const auto want =
        static_cast<std::size_t>(std::min<std::streamoff>(size - offset_, static_cast<std::streamoff>(max_bytes)));
    std::string chunk(want, '\0');
    in.seekg(offset_);
    in.read(chunk.data(), static_cast<std::streamsize>(want));
    chunk.resize(static_cast<std::size_t>(in.gcount()));
    offset_ += static_cast<std::streamoff>(chunk.size());
    partial_ += chunk;
    std::size_t start = 0;
    for (std::size_t nl; (nl = partial_.find('\n', start)) != std::string::npos; start = nl + 1)
      on_line(std::string_view(partial_).substr(start, nl - start));
    partial_.erase(0, start);
    return !chunk.empty();
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::streamoff offset_ = 0;
  std::string partial_;
};

}  // namespace grf::launch
