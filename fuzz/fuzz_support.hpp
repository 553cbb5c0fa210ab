// What the fuzz targets share: splitting an input into parts, and reporting a finding (a broken
// invariant: printed, then abort(), so that libFuzzer keeps the input as a crash).
#pragma once

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace grf::fuzz {

// A broken invariant: the message on stderr, then abort() (libFuzzer writes the input out).
[[noreturn]] inline void finding(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline void finding(const char* format, ...) {
  std::fputs("\n==== grf fuzz finding: ", stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputs("\n", stderr);
  std::abort();
}

// GRF_FUZZ_VERBOSE=1: each input's outcome on stderr (an error's message, or what was accepted),
// to check what seeds reach: `GRF_FUZZ_VERBOSE=1 fuzz_X -runs=0 fuzz/corpus/fuzz_X`.
inline bool verbose() {
  static const bool v = [] {
    const char* e = std::getenv("GRF_FUZZ_VERBOSE");
    return e != nullptr && e[0] == '1';
  }();
  return v;
}

inline void note(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline void note(const char* format, ...) {
  if (!verbose()) return;
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputs("\n", stderr);
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Takes the leading lines of `in` that start with `marker` (at most `max`), without the marker
// and the line end, and leaves the rest in `in`.
inline std::vector<std::string> takeMarkedLines(std::string_view& in, std::string_view marker, std::size_t max) {
  std::vector<std::string> out;
  while (out.size() < max && in.substr(0, marker.size()) == marker) {
    const std::size_t nl = in.find('\n');
    const std::string_view line =
        in.substr(marker.size(), nl == std::string_view::npos ? std::string_view::npos : nl - marker.size());
    out.emplace_back(line);
    in = nl == std::string_view::npos ? std::string_view() : in.substr(nl + 1);
  }
  return out;
}

// Splits `in` at the first line that is exactly `separator` ("a\nSEP\nb" -> "a\n", "b"); the
// second part is empty, and `found` false, when there is none.
inline std::pair<std::string, std::string> splitAtLine(std::string_view in, std::string_view separator,
                                                       bool* found = nullptr) {
  const std::string needle = "\n" + std::string(separator) + "\n";
  std::size_t at = std::string_view::npos;
  if (in.substr(0, needle.size() - 1) == needle.substr(1)) {
    at = 0;
  } else if (const std::size_t k = in.find(needle); k != std::string_view::npos) {
    at = k + 1;
  }
  if (found != nullptr) *found = at != std::string_view::npos;
  if (at == std::string_view::npos) return {std::string(in), std::string()};
  return {std::string(in.substr(0, at)), std::string(in.substr(at + separator.size() + 1))};
}

// The first character where `a` and `b` differ, with some context, for a finding's message.
inline std::string firstDifference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const std::size_t from = i > 80 ? i - 80 : 0;
  return "at byte " + std::to_string(i) + ":\n--- first:\n" + a.substr(from, 200) + "\n--- second:\n" +
         b.substr(from, 200);
}

}  // namespace grf::fuzz
