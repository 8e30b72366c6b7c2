// libFuzzer target: the quantity and coordinate parsers (core/Units.hpp) must either
// return a finite value or throw heatcover::Error (parse_threads: a count >= 1) — never crash, hang or return NaN.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "core/Units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  auto check = [](double v) {
    if (!std::isfinite(v)) std::abort();
  };
  try { check(heatcover::parse_length_m(s)); } catch (const heatcover::Error&) {}
  try { check(heatcover::parse_duration_s(s)); } catch (const heatcover::Error&) {}
  try { check(heatcover::parse_speed_mps(s)); } catch (const heatcover::Error&) {}
  try { check(heatcover::parse_budget(s).value); } catch (const heatcover::Error&) {}
  try {
    auto ll = heatcover::parse_lonlat(s);
    if (!(ll.first >= -180 && ll.first <= 180 && ll.second >= -90 && ll.second <= 90)) std::abort();
  } catch (const heatcover::Error&) {}
  try {
    auto rc = heatcover::parse_rowcol(s);
    if (rc.first < 0 || rc.second < 0) std::abort();
  } catch (const heatcover::Error&) {}
  try {
    if (!s.empty() && heatcover::parse_threads(s) < 1) std::abort();
  } catch (const heatcover::Error&) {}
  return 0;
}
