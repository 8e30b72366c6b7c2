#pragma once
// The one exception type of heatcover. The library throws it; pipeline/main maps
// its code to the process exit status documented in the README.
#include <stdexcept>
#include <string>

namespace heatcover {

// Exit statuses (README "Exit codes"). Values are part of the public contract.
enum class ExitCode : int {
  Ok = 0,
  Internal = 1,     // a bug or an unexpected library failure
  Usage = 2,        // bad command line or option value
  Input = 3,        // cannot read an input file
  Data = 4,         // input readable but invalid (no georeference, empty, bad labels...)
  Crs = 5,          // CRS or reprojection failure
  Infeasible = 6,   // the plan cannot be made (endurance reaches no cell, start outside grid...)
  Output = 7,       // cannot write an output (exists without --overwrite, permission...)
  Interrupted = 130 // SIGINT / SIGTERM
};

// what() is "stage: path: message" (path omitted when empty), always one line.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, std::string stage, std::string path, std::string message);

  ExitCode code() const noexcept { return code_; }
  const std::string& stage() const noexcept { return stage_; }
  const std::string& path() const noexcept { return path_; }
  const std::string& message() const noexcept { return message_; }

 private:
  ExitCode code_;
  std::string stage_;
  std::string path_;
  std::string message_;
};

// Shorthand so call sites read like the message they produce: the stage is the innermost
// one open on this thread (core/ErrorContext.hpp), "heatcover" when none is.
[[noreturn]] void fail(ExitCode code, const std::string& path, const std::string& message);
// The same naming the innermost path open on this thread (ScopedPath, core/ErrorContext.hpp),
// for the parsing helpers of a reader that opened the file's path once.
[[noreturn]] void fail_here(ExitCode code, const std::string& message);
// With an explicit stage, for a message that belongs to another stage than the open one.
[[noreturn]] void fail(ExitCode code, const std::string& stage, const std::string& path,
                       const std::string& message);

// Name of an exit code as printed in the README ("usage", "input", ...).
const char* exit_code_name(ExitCode code);

}  // namespace heatcover
