#pragma once
// How many threads a stage uses: --threads N | ALL_CPUS, defaulting to GDAL_NUM_THREADS
// (as GDAL's own utilities do), else ALL_CPUS. 1 runs everything on the calling thread.
#include <string>

namespace heatcover {

// CPUs this process may run on (sched_getaffinity, so taskset and cgroup cpusets count),
// at least 1.
int available_cpus();

// "ALL_CPUS" (any case) -> available_cpus(); a positive integer -> itself (at most 1024);
// "" -> the GDAL_NUM_THREADS configuration value (see set_gdal_num_threads) or
// environment variable when set, else ALL_CPUS. Anything else (0, -3, abc, 2x) throws
// Error(Usage) naming --threads (or GDAL_NUM_THREADS when the value came from it).
int parse_threads(const std::string& text);

// The value of GDAL's GDAL_NUM_THREADS configuration option when it was set through
// --config (the command line sets it here; core does not depend on GDAL). Empty = unset.
void set_gdal_num_threads(const std::string& value);

}  // namespace heatcover
