// heatcover render through the real binary: the PNG exists, has the legend panel beside the
// map, shows each UAV's colour where its route runs, and bad inputs fail cleanly.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "support/Exports.hpp"
#include "export/Palette.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;

namespace {

// Pixels of colour c (exactly) in img.
int count_colour(const cv::Mat& img, out::Rgb c) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto& p = img.at<cv::Vec3b>(y, x);
      n += p[0] == c.b && p[1] == c.g && p[2] == c.r;
    }
  return n;
}

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::temp_dir("render-cli");
    test::write_sample_inputs(dir, 2);
  }
  std::string dir;
};

TEST_F(RenderCommandTest, DrawsHeatRoutesAndLegend) {
  const std::string png = dir + "/q.png";
  const auto r = run_heatcover({"render", dir + "/heat.tif", dir + "/routes.geojson", "-o", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // 15 cols x 12 rows of cells at 40 px (the largest cell size drawn) plus the legend panel.
  EXPECT_GE(img.cols, 15 * 40 + 300);
  EXPECT_GE(img.rows, 12 * 40);
  EXPECT_GT(count_colour(img, out::uav_colour(1)), 500);
  EXPECT_GT(count_colour(img, out::uav_colour(2)), 500);
  EXPECT_EQ(count_colour(img, out::uav_colour(3)), 0);  // there is no UAV 3
  // The highest heat colour appears (map and colour bar).
  EXPECT_GT(count_colour(img, out::heat_colour(1.0)), 1000);
  EXPECT_EQ(test::run_shell("gdalinfo " + test::shell_quote(png)).exit_code, 0);
}

TEST_F(RenderCommandTest, HeatOnlyAndStdout) {
  const auto r = test::run_shell(test::shell_quote(HEATCOVER_BIN) + " render " + test::shell_quote(dir + "/heat.tif") +
                                 " -o - > " + test::shell_quote(dir + "/h.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(dir + "/h.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(count_colour(img, out::uav_colour(1)), 0);
}

TEST_F(RenderCommandTest, BadInputs) {
  auto r = run_heatcover({"render", dir + "/nope.tif", "-o", dir + "/x.png"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("nope.tif"), std::string::npos);
  // Routes planned on another raster: a waypoint outside this grid.
  const auto small = test::sample_heat(3, 3);
  geo::HeatWriteOptions ho;
  geo::write_heat_raster(small, dir + "/small.tif", ho);
  r = run_heatcover({"render", dir + "/small.tif", dir + "/routes.geojson", "-o", dir + "/x.png"});
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("outside the heat raster"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(dir + "/x.png"));
  ASSERT_EQ(run_heatcover({"render", dir + "/heat.tif", "-o", dir + "/y.png"}).exit_code, 0);
  r = run_heatcover({"render", dir + "/heat.tif", "-o", dir + "/y.png"});
  EXPECT_EQ(r.exit_code, 7);
}

}  // namespace
