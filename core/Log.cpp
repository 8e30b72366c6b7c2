#include "core/Log.hpp"

#include <cstdio>
#include <mutex>

#include "core/ErrorContext.hpp"

namespace heatcover {
namespace {
LogLevel g_level = LogLevel::Info;
std::mutex g_mutex;
void emit(const char* prefix, const std::string& message) {
  const std::string stage = current_stage();
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%s: %s%s\n", stage.c_str(), prefix, message.c_str());
}
}  // namespace

void set_log_level(LogLevel level) { g_level = level; }
LogLevel log_level() { return g_level; }

void log_info(const std::string& message) {
  if (g_level >= LogLevel::Info) emit("", message);
}
void log_debug(const std::string& message) {
  if (g_level >= LogLevel::Debug) emit("", message);
}
void log_warning(const std::string& message) {
  if (g_level >= LogLevel::Info) emit("warning: ", message);
}

}  // namespace heatcover
