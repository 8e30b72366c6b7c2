// libFuzzer target: vehicle profile text (INI or JSON) must give a profile that passes
// plan::profile_problem, or throw heatcover::Error — never crash or hang.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "pipeline/VehicleProfileFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto v = heatcover::pipeline::parse_vehicle_profile(text, "fuzz.ini");
    if (!heatcover::plan::profile_problem(v).empty() || v.name.empty()) std::abort();
    const double t = heatcover::plan::leg_time_s(40, 0, 0, v.cruise_speed_mps, v.accel_mps2, v.decel_mps2);
    if (!(t > 0)) std::abort();
  } catch (const heatcover::Error&) {
  }
  return 0;
}
