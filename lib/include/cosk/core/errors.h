#pragma once
/// \file
/// cosk's typed exceptions. Every message names the file or shape and says what is wrong, e.g.
/// "401.off: open mesh, 12 boundary edges".

#include <stdexcept>
#include <string>

namespace cosk {

/// The input is malformed or violates a precondition (bad file content, open mesh, bad params).
struct InvalidInput : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// A file or folder cannot be read or written.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A numerical method failed: a factorisation, an eigen-solve, a flow that did not converge.
struct SolverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Prefixes `what` with `context` ("file.off: what"), or returns `what` when context is empty.
inline std::string with_context(const std::string& context, const std::string& what) {
  return context.empty() ? what : context + ": " + what;
}

}  // namespace cosk
