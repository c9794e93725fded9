#pragma once
/// \file
/// Turning an exception escaping a per-shape stage into a `ShapeFailure` record; shared by both
/// engines so they report failures identically.

#include <cosk/core/errors.h>
#include <cosk/pipeline/family_result.h>

#include <exception>

namespace cosk {

/// Classifies `error` (InvalidInput, IoError, SolverError, other) and makes sure the message
/// names the file: it is prefixed with the file name unless it already starts with it.
ShapeFailure describe_failure(const std::filesystem::path& path, const std::string& stage,
                              const std::exception_ptr& error);

/// The error a shape gets when another input already has its name (file stem).
InvalidInput duplicate_name_error(const std::filesystem::path& path);

/// The error a shape gets when it exceeded its time budget after `stage`.
InvalidInput time_budget_error(double budget_seconds, const std::string& stage);

/// The failure as one line for stderr: "<message> (stage <stage>)".
std::string failure_line(const ShapeFailure& failure);

}  // namespace cosk
