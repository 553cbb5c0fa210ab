// How values are spelled in the YAML the project writes and in its error messages: numbers in
// their shortest round-trip form, strings double-quoted.
#pragma once

#include <charconv>
#include <string>

namespace grf::yaml {

// Shortest text that reads back as the same double; .nan, .inf and -.inf as YAML spells them.
std::string formatDouble(double v);

template <typename T>
std::string formatInt(T v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A double-quoted YAML string (backslash and quote escaped).
std::string quoted(const std::string& s);

}  // namespace grf::yaml
