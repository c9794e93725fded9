#pragma once
// Shared plumbing of the cosk subcommands: registration, --threads, exit codes.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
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

/// Runs `body` with at most `threads` worker threads (0: all cores).
int with_threads(int threads, const std::function<int()>& body);

}  // namespace cosk::cli
