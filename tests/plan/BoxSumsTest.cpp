// BoxSums (the incremental VwRR means) against the direct box scan vwrr_score.
#include "plan/BoxSums.hpp"

#include <gtest/gtest.h>

#include "plan/RandomMaps.hpp"
#include "plan/Svrec.hpp"

using namespace heatcover::plan;

TEST(BoxSums, AgreesWithADirectScanWhileCellsGetCovered) {
  std::vector<uint8_t> in(37 * 29, 1);
  for (int i = 0; i < 37 * 29; i += 17) in[size_t(i)] = 0;  // some no-data cells
  std::vector<float> heat = random_heat(37, 29, MapKind::Independent, 4);
  for (size_t i = 0; i < heat.size(); ++i)
    if (!in[i]) heat[i] = -1;
  const HeatGraph g(37, 29, heat);
  CoveredSet cov(g);
  cov.cover({3, 3});
  BoxSums sums(g, cov);
  Rng rng(2);
  for (int step = 0; step < 600; ++step) {
    const Cell c{int(rng.below(37)), int(rng.below(29))};
    for (int box : {1, 3, 5, 11}) {
      const double want = vwrr_score(g, cov, c, box);
      const double got = sums.mean(c, box);
      if (std::isinf(want))
        EXPECT_TRUE(std::isinf(got));
      else
        EXPECT_NEAR(got, want, 1e-6) << c.row << "," << c.col << " box " << box;
    }
    const Cell x{int(rng.below(37)), int(rng.below(29))};
    if (g.usable(x) && !cov.covered(x)) {
      cov.cover(x);
      sums.cover(x);
    }
  }
}
