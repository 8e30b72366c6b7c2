#pragma once
// Seeded random heat maps for the benchmarks and property tests (the paper's generator is
// not published). Both use the five heat levels 0, 0.25, 0.5, 0.75, 1.0 (r = -2, 0.5, 3,
// 5.5, 10) in equal shares:
//  - independent: every cell draws its level uniformly and independently;
//  - clustered: a smooth field (sum of cells/100 Gaussian bumps, centres uniform, radius
//    sigma uniform in [2, 6] cells, amplitude uniform in [0.5, 1]) plus 10% white noise, cut
//    at its 20/40/60/80% quantiles into the five levels, so hot cells form regions and the
//    level shares equal the independent map's.
//  - continuous: every cell draws its heat uniformly from [0, 1] (r = 10 h - 2 spread over
//    [-2, 8] with r = 10 only at h = 1), a stand-in for unquantised classifier output; used
//    by `bench best --kinds continuous` to check the optimiser on rewards without ties.
// Random numbers come from std::mt19937_64 with our own integer/real mapping, so a seed
// gives the same map with every standard library.
#include <cstdint>
#include <random>
#include <vector>

#include "plan/HeatGraph.hpp"

namespace heatcover::plan {

enum class MapKind { Independent, Clustered, Continuous };

std::vector<float> random_heat(int rows, int cols, MapKind kind, uint64_t seed);
HeatGraph random_heat_graph(int rows, int cols, MapKind kind, uint64_t seed);

// n distinct-if-possible usable start cells, uniform, from the seed (the paper's random
// start vertices).
std::vector<Cell> random_start_cells(const HeatGraph& g, int n, uint64_t seed);

// Portable helpers: mt19937_64's output sequence is fixed by the standard, the
// distributions are not, so the mapping to integers and reals is ours.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  uint64_t next() { return engine_(); }
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  uint64_t below(uint64_t n) {  // [0, n), unbiased (rejection)
    if (n == 0) return 0;
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do x = engine_();
    while (x >= limit);
    return x % n;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace heatcover::plan
