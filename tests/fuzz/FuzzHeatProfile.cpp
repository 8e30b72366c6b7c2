// libFuzzer target: heat profile (class,heat) and land-cover table (code,heat[,name]) CSV
// text must give a table whose every heat is in [0, 1] and every name non-empty, or throw
// heatcover::Error — never crash or hang.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "classify/HeatProfile.hpp"
#include "core/Error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto p = heatcover::classify::parse_profile_csv(text, "fuzz.csv");
    if (p.entries.empty()) std::abort();
    for (const auto& e : p.entries) {
      if (!(e.heat >= 0 && e.heat <= 1) || e.name.empty()) std::abort();
      if (p.index_of(e.name) < 0) std::abort();
    }
    (void)p.known_classes();
  } catch (const heatcover::Error&) {
  }
  try {
    const auto t = heatcover::classify::parse_landcover_csv(text, "fuzz.csv");
    if (t.classes.empty()) std::abort();
    for (const auto& c : t.classes) {
      if (!(c.heat >= 0 && c.heat <= 1) || c.name.empty()) std::abort();
      if (t.index_of(c.code) < 0) std::abort();
    }
    (void)t.known_codes();
  } catch (const heatcover::Error&) {
  }
  return 0;
}
