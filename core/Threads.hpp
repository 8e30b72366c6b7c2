#pragma once
// Worker thread counts: `--threads N` or `ALL_CPUS`, as GDAL's utilities take them.
#include <string>

namespace heatcover {

// "ALL_CPUS" (any case) -> the hardware's thread count (at least 1); "N" -> N (N >= 1).
// Empty text: the GDAL_NUM_THREADS environment variable if set, else ALL_CPUS.
// Throws Error(Usage) naming --threads otherwise (0, negative, not a number).
int parse_threads(const std::string& text);

}  // namespace heatcover
