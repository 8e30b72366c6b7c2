// classify on the Joplin tornado scene (xBD, ../shared/data/imagery/joplin_xbd_tornado, not
// bundled: non-commercial): labels from the graded footprints west of a line, --before the
// pre-event image, heat scored on the cells east of it against the footprint rule applied to
// every footprint. Skipped, saying why, when the scene is absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "classify/Classify.hpp"
#include "classify/Labels.hpp"
#include "geo/Gdal.hpp"
#include "geo/HeatRaster.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

// HEATCOVER_SHARED_IMAGERY (environment) or ../shared/data/imagery beside the source tree.
std::string joplin_dir() {
  const char* env = std::getenv("HEATCOVER_SHARED_IMAGERY");
  const std::string base = env && *env ? env : std::string(HEATCOVER_SHARED_IMAGERY);
  return base + "/joplin_xbd_tornado";
}

// Mann-Whitney AUC: the chance that a cell of pos has more heat than one of neg (ties half).
double auc(const std::vector<float>& pos, const std::vector<float>& neg) {
  double wins = 0;
  for (float p : pos)
    for (float n : neg) wins += p > n ? 1.0 : p == n ? 0.5 : 0.0;
  return wins / (double(pos.size()) * double(neg.size()));
}

}  // namespace

TEST(FootprintsJoplin, WestLabelsRankTheEastsHeat) {
  const std::string dir = joplin_dir();
  const std::string post = dir + "/joplin_xbd_post_20110529_worldview2.tif";
  const std::string pre = dir + "/joplin_xbd_pre_20090808_quickbird2.tif";
  const std::string footprints = dir + "/joplin_xbd_post_footprints_epsg32615.geojson";
  if (!std::filesystem::exists(post) || !std::filesystem::exists(footprints))
    GTEST_SKIP() << "the Joplin scene is not at " << dir << " (set HEATCOVER_SHARED_IMAGERY)";
  geo::init_gdal();
  const std::string out = test::temp_dir("footprints-joplin");
  // The footprints clipped at x = 366503.811 (17 cells of 40 m from the image's west edge).
  const double split_x = 365823.811 + 17 * 40.0;
  const std::string west = out + "/west.gpkg";
  const auto r = test::run_shell("ogr2ogr -f GPKG -overwrite -nlt PROMOTE_TO_MULTI " + test::shell_quote(west) + " " +
                                 test::shell_quote(footprints) + " -clipsrc 365000 4102000 " + std::to_string(split_x) +
                                 " 4104000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ClassifyOptions o;
  o.image = post;
  o.before = pre;
  o.labels = west;
  o.profile = "damage";
  o.label_options.class_map = std::string(HEATCOVER_SAMPLES) + "/damage/xbd_grades.csv";
  o.label_options.footprints.enabled = true;
  o.label_options.footprints.open_class = "open";
  o.heat_from = ClassifyOptions::HeatFrom::Expected;
  o.flag_unknown = false;
  o.features.max_pixels_per_cell = 40;  // 1.1 m samples: a quarter of the pixels, for time
  o.threads = 2;
  o.output = out + "/heat.tif";
  const ClassifyResult res = run_classify(o);
  EXPECT_TRUE(res.footprints.used);
  EXPECT_GT(res.footprints.building_cells, 50);
  EXPECT_GT(res.footprints.open_cells, 10);

  // The truth: the same rule on every footprint; scored east of the split only.
  LabelOptions all = o.label_options;
  const HeatProfile profile = load_profile("damage");
  const CellLabels truth = read_labels(footprints, res.heat.grid, profile, all);
  std::vector<float> collapsed, intact, building, open;
  const geo::CellGrid& g = res.heat.grid;
  for (int row = 0; row < g.rows; ++row)
    for (int col = 0; col < g.cols; ++col) {
      const size_t i = size_t(row) * g.cols + col;
      if (g.origin_x + col * g.cell_size_m < split_x - 1e-6 || truth.cell_class[i] < 0 || res.heat.heat[i] < 0) continue;
      ASSERT_EQ(res.cells.labelled[i], 0) << "an eastern cell was labelled";
      const std::string name = profile.entries[size_t(truth.cell_class[i])].name;
      const float h = res.heat.heat[i];
      (name == "open" ? open : building).push_back(h);
      if (name == "collapsed") collapsed.push_back(h);
      if (name == "intact") intact.push_back(h);
    }
  ASSERT_GT(collapsed.size(), 5u);
  ASSERT_GT(intact.size(), 20u);
  ASSERT_GT(open.size(), 20u);
  // Below what docs/damage.md measures (with every pixel), above what a useless heat gives.
  EXPECT_GT(auc(building, open), 0.8);
  EXPECT_GT(auc(collapsed, intact), 0.8);
}
