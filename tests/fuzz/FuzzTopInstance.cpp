// libFuzzer target: Chao TOP instance files and best-known-score tables (plan/Top.hpp).
// Any text must give an instance with finite values and at least start and end points, or
// throw heatcover::Error. The reader takes a path, so the bytes go to a per-process file.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/Error.hpp"
#include "plan/Top.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/heatcover-fuzz-top-" + std::to_string(::getpid()) + ".txt";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto inst = heatcover::plan::read_top_instance(path);
    if (inst.points.size() < 2 || inst.vehicles < 1 || !std::isfinite(inst.tmax)) std::abort();
    for (const auto& p : inst.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.score)) std::abort();
    if (inst.points.size() <= 64) (void)heatcover::plan::top_problem(inst);
  } catch (const heatcover::Error&) {
  }
  try {
    for (const auto& [name, score] : heatcover::plan::read_top_bks(path))
      if (name.empty() || !std::isfinite(score)) std::abort();
  } catch (const heatcover::Error&) {
  }
  return 0;
}
