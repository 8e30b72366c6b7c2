// The VHR texture and shape features (classify/VhrFeatures.hpp) on synthetic strips: roofs
// raise the building index, one direction of stripes the coherence; they switch on by the
// pixel size only (1 m or finer), so 5 m models keep their features.
#include "classify/VhrFeatures.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "classify/ChangeFeatures.hpp"
#include "classify/Features.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

// One row of 3 cells of 64 x 64 samples, one grey band: value(col, x, y) in [0, 255].
geo::CellRowPixels row(const std::function<float(int, int, int)>& value) {
  geo::CellRowPixels px;
  px.cols = 3;
  px.ppc = 64;
  px.bands = 1;
  const int w = px.cols * px.ppc;
  px.values.resize(size_t(w) * px.ppc);
  px.valid.assign(px.values.size(), 1);
  for (int y = 0; y < px.ppc; ++y)
    for (int x = 0; x < w; ++x) px.values[size_t(y) * w + x] = value(x / px.ppc, x % px.ppc, y);
  return px;
}

int column(const std::string& name) {
  const auto names = vhr_feature_names();
  return int(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

TEST(VhrFeatures, RoofsStripesAndLawn) {
  ASSERT_EQ(int(vhr_feature_names().size()), vhr_feature_count());
  // Cell 0: bright 10 x 10 roofs on a dark ground; cell 1: stripes along x; cell 2: flat lawn.
  const geo::CellRowPixels px = row([](int c, int x, int y) -> float {
    if (c == 0) return (x % 20 < 10 && y % 20 < 10) ? 220.0f : 70.0f;
    if (c == 1) return y % 6 < 3 ? 200.0f : 60.0f;
    return 100.0f + float((x * 13 + y * 7) % 5);
  });
  cv::Mat grey(px.ppc, px.cols * px.ppc, CV_32F);
  for (int y = 0; y < px.ppc; ++y)
    for (int x = 0; x < grey.cols; ++x) grey.at<float>(y, x) = px.values[size_t(y) * grey.cols + x] / 255.0f;
  const cv::Mat f = vhr_row_features(grey, px);
  ASSERT_EQ(f.rows, 3);
  const int mbi = column("vhr_mbi_mean"), coherence = column("vhr_coherence_weighted"), edges = column("vhr_edges_010");
  EXPECT_GT(f.at<float>(0, mbi), 5 * f.at<float>(2, mbi));
  EXPECT_GT(f.at<float>(1, coherence), 0.9f);
  EXPECT_LT(f.at<float>(0, coherence), f.at<float>(1, coherence));
  EXPECT_GT(f.at<float>(0, edges), f.at<float>(2, edges));
  double lbp = 0;
  for (int i = 0; i < 10; ++i) lbp += f.at<float>(2, i);
  EXPECT_NEAR(lbp, 1.0, 1e-5);  // a histogram
}

TEST(VhrFeatures, ChosenByThePixelSize) {
  EXPECT_TRUE(is_vhr_pixel(0.3));
  EXPECT_TRUE(is_vhr_pixel(1.0));
  EXPECT_FALSE(is_vhr_pixel(2.5));
  EXPECT_FALSE(is_vhr_pixel(5.0));
  BandLayout layout;
  layout.bands = 4;
  layout.roles.red = 0;
  layout.roles.green = 1;
  layout.roles.blue = 2;
  layout.roles.nir = 3;
  FeatureOptions five_m, half_m;
  half_m.vhr = true;
  EXPECT_EQ(base_feature_count(layout, half_m), base_feature_count(layout, five_m) + vhr_feature_count());
  geo::RasterInfo info;
  info.pixel_size_x_m = info.pixel_size_y_m = 5.0;
  const FeatureOptions coarse = prepare_image_features(FeatureOptions{}, info, "", "");
  EXPECT_FALSE(coarse.vhr);
  EXPECT_EQ(coarse.max_pixels_per_cell, FeatureOptions{}.max_pixels_per_cell);
  info.pixel_size_x_m = info.pixel_size_y_m = 0.45;
  const FeatureOptions fine = prepare_image_features(FeatureOptions{}, info, "", "");
  EXPECT_TRUE(fine.vhr);
  EXPECT_EQ(fine.max_pixels_per_cell, kVhrPixelsPerCell);
}
