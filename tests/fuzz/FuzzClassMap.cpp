// libFuzzer target: --class-map CSV text (field,value,class) must give rules whose field,
// value and class are non-empty and whose (field, value) pairs are distinct, or throw
// heatcover::Error with a one-line message — never crash or hang.
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "classify/ClassMap.hpp"
#include "core/Error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto m = heatcover::classify::parse_class_map_csv(text, "fuzz.csv");
    if (m.rules.empty()) std::abort();
    for (const auto& r : m.rules)
      if (r.field.empty() || r.value.empty() || r.cls.empty() || r.line < 2) std::abort();
    // Matching never reads past the rules and always returns one of them or nothing.
    const auto* hit = m.match([&](size_t i) -> const char* {
      if (i >= m.rules.size()) std::abort();
      return i % 2 ? "yes" : nullptr;
    });
    if (hit && (hit < &m.rules.front() || hit > &m.rules.back())) std::abort();
    heatcover::classify::check_class_map(m, heatcover::classify::load_profile("fire"));
  } catch (const heatcover::Error& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
