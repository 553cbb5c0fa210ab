// Count options of the command lines (--steps, --seed, --threads, --jobs, --id, --agents ...):
// plain decimal non-negative integers, checked before CLI11 converts them. CLI11 2.1 reads an
// unsigned option with strtoull, which takes "-5" as 2^64 - 5, "010" as octal and saturates on
// overflow; here each of those is an error naming the option and the value, and grf::cli::parse
// exits with 2 on it:  grf-sim: --steps: must be a non-negative integer, got '-5'
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace grf::cli {

// A bad count option; parse() prints "<program>: <what>" and returns 2.
class CountError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whether `text` is a plain decimal integer: digits only, no sign, no spaces.
inline bool isDecimal(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

// `text` as a count in [lo, hi]: the value, or what is wrong with it ("must be ...").
struct CountParse {
  std::uint64_t value = 0;
  std::string problem;  ///< empty if `text` is a count in [lo, hi]
};

inline CountParse parseCount(std::string_view text, std::uint64_t lo = 0,
                             std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  CountParse r;
  if (!isDecimal(text)) {
    r.problem = "must be a non-negative integer";
    return r;
  }
  bool overflow = false;
  for (const char ch : text) {
    const auto digit = static_cast<std::uint64_t>(ch - '0');
    if (r.value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) overflow = true;
    if (overflow) break;
    r.value = r.value * 10 + digit;
  }
  if (overflow || r.value < lo || r.value > hi) {
    r.problem = lo == 0 ? "must be at most " + std::to_string(hi)
                        : "must be from " + std::to_string(lo) + " to " + std::to_string(hi);
  }
  return r;
}

// "N" or "FIRST-LAST" of counts <= hi with FIRST <= LAST ("7" is 7-7): the range, or what is
// wrong with it.
struct CountRangeParse {
  std::pair<std::uint64_t, std::uint64_t> value{0, 0};
  std::string problem;  ///< empty if `text` is such a range
};

inline CountRangeParse parseCountRange(std::string_view text,
                                       std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  CountRangeParse r;
  const auto dash = text.find('-');
  const std::string_view first = text.substr(0, dash);
  const std::string_view last = dash == std::string_view::npos ? first : text.substr(dash + 1);
  if (!isDecimal(first) || !isDecimal(last)) {
    r.problem = "must be N or FIRST-LAST of non-negative integers";
    return r;
  }
  const CountParse a = parseCount(first, 0, hi), b = parseCount(last, 0, hi);
  if (!a.problem.empty()) {
    r.problem = a.problem;
  } else if (!b.problem.empty()) {
    r.problem = b.problem;
  } else if (a.value > b.value) {
    r.problem = "FIRST must be <= LAST";
  } else {
    r.value = {a.value, b.value};
  }
  return r;
}

// The option's name for messages: "--steps" (the long name if it has one).
inline std::string optionName(const CLI::Option* opt) { return opt->get_name(false, false); }

// Adds a count option bound to `var` (an unsigned or signed integer), accepting the decimal
// integers in [lo, hi] (default: 0 up to the largest value of T). Anything else (a sign, a
// fraction, hex, too large a value) throws CountError from parse(). A leading zero is decimal.
template <typename T>
CLI::Option* addCount(CLI::App& app, const std::string& name, T& var, const std::string& description,
                      std::uint64_t lo = 0,
                      std::uint64_t hi = static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "a count is an integer");
  CLI::Option* opt = app.add_option(name, var, description);
  opt->transform(CLI::Validator(
      [opt, lo, hi](std::string& text) {
        const CountParse c = parseCount(text, lo, hi);
        if (!c.problem.empty()) throw CountError(optionName(opt) + ": " + c.problem + ", got '" + text + "'");
        text = std::to_string(c.value);  // CLI11 would read a leading 0 as octal
        return std::string();
      },
      // Shown in --help after the type, as CLI::Range does: "UINT:INT in [1 - 1024]".
      lo > 0 || hi < static_cast<std::uint64_t>(std::numeric_limits<T>::max())
          ? "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]"
          : std::string()));
  return opt;
}

// Adds an "N or FIRST-LAST" option (counts <= hi), kept as the text in `var`; read it after
// parse() with parseCountRange(var, hi).value. A bad value throws CountError from parse().
inline CLI::Option* addCountRange(CLI::App& app, const std::string& name, std::string& var,
                                  const std::string& description,
                                  std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
  CLI::Option* opt = app.add_option(name, var, description);
  opt->check(CLI::Validator(
      [opt, hi](std::string& text) {
        const CountRangeParse r = parseCountRange(text, hi);
        if (!r.problem.empty()) throw CountError(optionName(opt) + ": " + r.problem + ", got '" + text + "'");
        return std::string();
      },
      ""));
  return opt;
}

// CLI11_PARSE with the count errors reported as "<program>: <message>" and exit code 2: nullopt
// to go on, else the exit code to return from main (0 after --help).
inline std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CountError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return std::nullopt;
}

}  // namespace grf::cli
