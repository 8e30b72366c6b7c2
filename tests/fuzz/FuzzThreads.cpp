// libFuzzer target: --threads values (core/Threads.hpp parse_threads) must give a count in
// [1, 1024] or throw heatcover::Error(Usage) — never crash or return another count. The
// same text as GDAL_NUM_THREADS (an empty --threads follows it) must behave alike.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "core/Threads.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  auto check = [](int n) {
    if (n < 1 || n > 1024) std::abort();
  };
  auto usage_only = [](const heatcover::Error& e) {
    if (e.code() != heatcover::ExitCode::Usage) std::abort();
  };
  try { check(heatcover::parse_threads(s)); } catch (const heatcover::Error& e) { usage_only(e); }
  heatcover::set_gdal_num_threads(s);
  try { check(heatcover::parse_threads("")); } catch (const heatcover::Error& e) { usage_only(e); }
  heatcover::set_gdal_num_threads("");
  return 0;
}
