// libFuzzer target: --sweep-width values and CSV files (plan/Detection.hpp) must give
// positive finite widths or throw heatcover::Error(Usage), never crash.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "plan/Detection.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  auto check = [](const heatcover::plan::DetectionModel& m) {
    if (!m.by_class && !(m.sweep_width_m > 0 && std::isfinite(m.sweep_width_m))) std::abort();
    for (const auto& [name, w] : m.width_by_class)
      if (name.empty() || !(w > 0) || !std::isfinite(w)) std::abort();
  };
  for (int csv = 0; csv < 2; ++csv) {
    heatcover::plan::DetectionModel m;
    try {
      if (csv) heatcover::plan::parse_sweep_width_csv(s, "widths.csv", m);
      else heatcover::plan::parse_sweep_width(s, m);
      check(m);
    } catch (const heatcover::Error& e) {
      if (e.code() != heatcover::ExitCode::Usage) std::abort();
    }
  }
  return 0;
}
