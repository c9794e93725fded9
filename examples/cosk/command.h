#pragma once
// Shared plumbing of the cosk subcommands: registration, --threads, exit codes.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace cosk::cli {

/// Exit codes of the command-line contract (DESIGN.md).
enum ExitCode : int { ok = 0, failure = 1, usage = 2, invalid_input = 3 };

/// What a subcommand runs once its arguments parsed; returns the exit code.
using Action = std::function<int()>;

/// Registers a subcommand on `app`; when it is selected, `selected` receives its action.
using Registrar = void (*)(CLI::App& app, Action& selected);

/// Adds `--threads N` (default: all cores) to a subcommand.
inline void add_threads_option(CLI::App& sub, int& threads) {
  sub.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
}

/// A check for a floating-point option: a finite number in [lo, hi]. CLI::Range and
/// CLI::NonNegativeNumber let "nan" through (every comparison with NaN is false).
inline CLI::Validator finite_number_in(double lo, double hi = std::numeric_limits<double>::max()) {
  const auto shortest = [](double x) {  // 0, 0.01, 1: not std::to_string's 0.000000
    std::ostringstream out;
    out << x;
    return out.str();
  };
  const bool unbounded = hi == std::numeric_limits<double>::max();
  const std::string wanted = unbounded ? "a finite number >= " + shortest(lo)
                                       : "a finite number in [" + shortest(lo) + ", " + shortest(hi) + "]";
  return CLI::Validator(
      [lo, hi, wanted](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && std::isfinite(v) && v >= lo && v <= hi
                   ? std::string()
                   : "must be " + wanted + ", not " + text;
      },
      unbounded ? "FINITE >= " + shortest(lo) : "FINITE in [" + shortest(lo) + " - " + shortest(hi) + "]");
}

/// Runs `body` with at most `threads` worker threads (0: all cores).
int with_threads(int threads, const std::function<int()>& body);

}  // namespace cosk::cli
