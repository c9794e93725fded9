#include <cosk/pipeline/shape_failure.h>

#include <cosk/core/errors.h>

#include <algorithm>

namespace cosk {

ShapeFailure describe_failure(const std::filesystem::path& path, const std::string& stage,
                              const std::exception_ptr& error) {
  ShapeFailure failure{.name = path.stem().string(), .path = path, .stage = stage};
  try {
    std::rethrow_exception(error);
  } catch (const InvalidInput& e) {
    failure.error = "InvalidInput";
    failure.message = e.what();
  } catch (const IoError& e) {
    failure.error = "IoError";
    failure.message = e.what();
  } catch (const SolverError& e) {
    failure.error = "SolverError";
    failure.message = e.what();
  } catch (const std::bad_alloc&) {
    failure.error = "OutOfMemory";
    failure.message = "out of memory";
  } catch (const std::exception& e) {
    failure.error = "Error";
    failure.message = e.what();
  } catch (...) {
    failure.error = "Error";
    failure.message = "unknown error";
  }
  // One line, naming the file.
  std::replace(failure.message.begin(), failure.message.end(), '\n', ' ');
  const std::string file = path.filename().string();
  if (failure.message.find(file) == std::string::npos)
    failure.message = with_context(file, failure.message);
  return failure;
}

InvalidInput duplicate_name_error(const std::filesystem::path& path) {
  return InvalidInput(path.filename().string() + ": another input has the shape name '" +
                      path.stem().string() + "'");
}

InvalidInput time_budget_error(double budget_seconds, const std::string& stage) {
  return InvalidInput("time budget of " + std::to_string(budget_seconds) +
                      " s exceeded after stage " + stage);
}

std::string failure_line(const ShapeFailure& failure) {
  return failure.message + " (stage " + failure.stage + ")";
}

}  // namespace cosk
