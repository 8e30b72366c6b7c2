// libFuzzer target: the --wind parser (plan/Wind.hpp) must either return a finite speed >= 0
// and a direction in [0, 360), or throw heatcover::Error (usage) — never crash, hang or return NaN.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "plan/Wind.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  try {
    const heatcover::plan::Wind w = heatcover::plan::parse_wind(s);
    if (!(std::isfinite(w.speed_mps) && w.speed_mps >= 0)) std::abort();
    if (!(w.from_deg >= 0 && w.from_deg < 360)) std::abort();
    if (heatcover::plan::format_wind(w).empty()) std::abort();
  } catch (const heatcover::Error& e) {
    if (e.code() != heatcover::ExitCode::Usage) std::abort();
  }
  return 0;
}
