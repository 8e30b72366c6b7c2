// Change features against a pre-event image (classify/ChangeFeatures.hpp) on synthetic
// rasters in /vsimem/: a shift of a few pixels leaves the match high, new content lowers
// it; a --before of other bands, pixel size or place is refused before anything is written.
#include "classify/ChangeFeatures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "classify/Classify.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/SyntheticRaster.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

// Houses: bright 12 x 12 px squares every 24 px, shifted by (dx, dy) px; 0.5 m pixels.
double houses(int x, int y, int dx, int dy) {
  const int u = ((x - dx) % 24 + 24) % 24, v = ((y - dy) % 24 + 24) % 24;
  return (u < 12 && v < 12) ? 200.0 + (x * 7 % 13) : 60.0 + ((x * 31 + y * 17) % 11);
}

std::string raster(const std::string& name, std::function<double(int, int, int)> value, int bands = 3,
                   double pixel = 0.5, double x0 = 500000) {
  test::SyntheticRaster r;
  r.path = "/vsimem/change-" + name + ".tif";
  r.width = r.height = 160;  // 2 x 2 cells of 40 m
  r.bands = bands;
  r.gt = {x0, pixel, 0, 5000000, 0, -pixel};
  r.value = std::move(value);
  return test::write_raster(r);
}

cv::Mat features_of(const std::string& post, const std::string& pre) {
  geo::init_gdal();
  const geo::RasterInfo info = geo::describe_raster(post, geo::GridOptions{});
  geo::PixelReadOptions read;
  read.max_pixels_per_cell = 80;
  geo::CellPixelReader a(post, info.grid, read), b(pre, info.grid, read);
  BandLayout layout;
  layout.bands = a.band_count();
  layout.roles = a.roles();
  layout.scale = a.scale();
  std::vector<float> valid;
  const cv::Mat f = change_row_features(a.read_row(0), b.read_row(0), layout, valid);
  EXPECT_NEAR(valid[0], 1.0f, 1e-6);
  return f;
}

int column(const std::string& name) {
  const auto names = change_feature_names();
  return int(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

TEST(ChangeFeatures, ShiftOfAFewPixelsStillMatchesNewContentDoesNot) {
  ASSERT_EQ(int(change_feature_names().size()), change_feature_count());
  const std::string post = raster("post", [](int, int x, int y) { return houses(x, y, 0, 0); });
  const std::string shifted = raster("shifted", [](int, int x, int y) { return 0.6 * houses(x, y, 2, 1) + 20; });
  const std::string rubble = raster("rubble", [](int, int x, int y) { return double((x * 7919 + y * 104729) % 251); });
  const cv::Mat same = features_of(post, shifted), changed = features_of(post, rubble);
  const int match = column("chg_match_grey"), zero = column("chg_match_zero"), blocks = column("chg_block_match_mean");
  // A shift of (2, 1) px and another gain and offset: the best match is still near 1 ...
  EXPECT_GT(same.at<float>(0, match), 0.9f);
  EXPECT_GT(same.at<float>(0, blocks), 0.8f);
  // ... though without a shift the images correlate less.
  EXPECT_LT(same.at<float>(0, zero), same.at<float>(0, match) - 0.2f);
  EXPECT_LT(changed.at<float>(0, match), 0.3f);
  EXPECT_GT(changed.at<float>(0, column("chg_hist_chi2")), same.at<float>(0, column("chg_hist_chi2")));
}

TEST(ChangeFeatures, BlueTarpsAreCounted) {
  const std::string post = raster("tarp", [](int b, int x, int y) {
    const bool tarp = x >= 10 && x < 50 && y >= 10 && y < 50;
    return tarp ? (b == 2 ? 220.0 : 60.0) : houses(x, y, 0, 0);
  });
  const std::string pre = raster("tarp-pre", [](int, int x, int y) { return houses(x, y, 0, 0); });
  const cv::Mat f = features_of(post, pre);
  EXPECT_NEAR(f.at<float>(0, column("chg_tarp_after")), 1600.0 / 6400.0, 0.02);
  EXPECT_NEAR(f.at<float>(0, column("chg_tarp_rise")), 1600.0 / 6400.0, 0.02);
  EXPECT_NEAR(f.at<float>(1, column("chg_tarp_after")), 0.0, 1e-6);
}

TEST(ChangeFeatures, BadBeforeIsRefusedBeforeAnythingIsWritten) {
  geo::init_gdal();
  const std::string post = raster("bad-post", [](int, int x, int y) { return houses(x, y, 0, 0); });
  const std::string dir = test::temp_dir("change-bad");
  struct Case {
    std::string name, path;
  };
  const std::vector<Case> cases = {
      {"bands", raster("bad-bands", [](int, int x, int y) { return houses(x, y, 0, 0); }, 1)},
      {"pixel", raster("bad-pixel", [](int, int x, int y) { return houses(x, y, 0, 0); }, 3, 0.6)},
      {"far", raster("bad-far", [](int, int x, int y) { return houses(x, y, 0, 0); }, 3, 0.5, 600000)},
  };
  for (const Case& c : cases) {
    ClassifyOptions o;
    o.image = post;
    o.labels = "/vsimem/never-read.geojson";
    o.before = c.path;
    o.output = dir + "/heat-" + c.name + ".tif";
    o.report = dir + "/report-" + c.name + ".json";
    try {
      run_classify(o);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Data) << c.name << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(test::file_exists(o.output)) << c.name;
    EXPECT_FALSE(test::file_exists(o.report)) << c.name;
  }
}

TEST(ChangeFeatures, ModelNeedsBeforeExactlyWhenTrainedWithIt) {
  geo::init_gdal();
  const std::string post = raster("model-post", [](int, int x, int y) { return houses(x, y, 0, 0); });
  const geo::RasterInfo info = geo::describe_raster(post, geo::GridOptions{});
  FeatureOptions with;
  with.change = true;
  EXPECT_EQ(test::usage_error([&] { prepare_image_features(with, info, "", "m.yml"); }).empty(), false);
  EXPECT_EQ(test::usage_error([&] { prepare_image_features(FeatureOptions{}, info, post, "m.yml"); }).empty(), false);
  const FeatureOptions fresh = prepare_image_features(FeatureOptions{}, info, post, "");
  EXPECT_TRUE(fresh.change);
  EXPECT_TRUE(fresh.vhr);  // 0.5 m pixels
  EXPECT_EQ(fresh.before, post);
}
