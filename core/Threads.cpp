#include "core/Threads.hpp"

#include <sched.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover {
namespace {

constexpr int kMaxThreads = 1024;

std::mutex g_mutex;
std::string g_gdal_num_threads;  // from --config GDAL_NUM_THREADS

bool all_cpus(const std::string& s) {
  std::string u;
  for (char c : s) u += char(std::toupper(static_cast<unsigned char>(c)));
  return u == "ALL_CPUS";
}

}  // namespace

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

void set_gdal_num_threads(const std::string& value) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_gdal_num_threads = value;
}

int parse_threads(const std::string& text) {
  std::string value = text;
  std::string what = "--threads";
  if (value.empty()) {
    {
      std::lock_guard<std::mutex> lock(g_mutex);
      value = g_gdal_num_threads;
    }
    if (value.empty()) {
      const char* env = std::getenv("GDAL_NUM_THREADS");
      value = env ? env : "";
    }
    if (value.empty()) return available_cpus();
    what = "GDAL_NUM_THREADS";
  }
  if (all_cpus(value)) return available_cpus();
  bool digits = !value.empty() && value.size() <= 9;
  for (char c : value) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  const long n = digits ? std::strtol(value.c_str(), nullptr, 10) : 0;
  if (n < 1 || n > kMaxThreads)
    fail(ExitCode::Usage, "", what + " '" + value + "': expected a number of threads from 1 to " +
                                  std::to_string(kMaxThreads) + " or ALL_CPUS");
  return int(n);
}


}  // namespace heatcover
