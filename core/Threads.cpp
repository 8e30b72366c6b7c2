#include "core/Threads.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <thread>

#include "core/Error.hpp"

namespace heatcover {

int parse_threads(const std::string& text) {
  std::string t = text;
  bool from_env = false;
  if (t.empty()) {
    const char* env = std::getenv("GDAL_NUM_THREADS");
    from_env = env && *env;
    t = from_env ? env : "ALL_CPUS";
  }
  std::string upper = t;
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "ALL_CPUS") return std::max(1, int(std::thread::hardware_concurrency()));
  const bool digits = !t.empty() && t.size() <= 6 &&
                      std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int n = digits ? std::atoi(t.c_str()) : 0;
  if (n < 1)
    fail(ExitCode::Usage, "options", "",
         (from_env ? "GDAL_NUM_THREADS '" + t + "' (the default of --threads)" : "--threads '" + t + "'") +
             ": expected a whole number >= 1 or ALL_CPUS");
  return n;
}

}  // namespace heatcover
