#pragma once
// Logging goes to stderr only (stdout carries data). -q sets the level to Quiet.
#include <string>

namespace heatcover {

enum class LogLevel { Quiet = 0, Info = 1, Debug = 2 };

void set_log_level(LogLevel level);
LogLevel log_level();

// "stage: message" on stderr when the level allows it, naming the innermost stage open on
// this thread (core/ErrorContext.hpp).
void log_info(const std::string& message);
void log_debug(const std::string& message);
// Warnings show unless -q.
void log_warning(const std::string& message);

}  // namespace heatcover
