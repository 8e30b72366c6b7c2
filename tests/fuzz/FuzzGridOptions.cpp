// libFuzzer target: the shard and lattice option parsers (pipeline/GridCli.hpp) must either
// return values in range or throw heatcover::Error: never crash, hang or return NaN.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "pipeline/GridCli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  // One token, and the same text split at spaces (the four-token form).
  std::vector<std::string> tokens;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t sp = s.find(' ', start);
    tokens.push_back(s.substr(start, sp == std::string::npos ? std::string::npos : sp - start));
    if (sp == std::string::npos) break;
    start = sp + 1;
  }
  try {
    const auto o = heatcover::cli::parse_grid_origin(s);
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) std::abort();
  } catch (const heatcover::Error&) {}
  for (const auto& t : {std::vector<std::string>{s}, tokens}) {
    try {
      const auto w = heatcover::cli::parse_srcwin(t);
      if (w[2] <= 0 || w[3] <= 0) std::abort();
    } catch (const heatcover::Error&) {}
    try {
      const auto p = heatcover::cli::parse_projwin(t);
      for (double v : p)
        if (!std::isfinite(v)) std::abort();
    } catch (const heatcover::Error&) {}
  }
  return 0;
}
