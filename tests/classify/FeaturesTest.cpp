#include "classify/Features.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace heatcover;
using namespace heatcover::classify;

namespace {

BandLayout rgbn() {
  BandLayout l;
  l.bands = 4;
  l.roles.red = 0;
  l.roles.green = 1;
  l.roles.blue = 2;
  l.roles.nir = 3;
  l.scale = 1.0 / 255.0;
  return l;
}

// A row of `cols` cells of ppc x ppc pixels; cell c has constant band values v[c].
geo::CellRowPixels uniform_row(const std::vector<std::array<float, 4>>& v, int ppc, int bands = 4) {
  geo::CellRowPixels px;
  px.cols = int(v.size());
  px.ppc = ppc;
  px.bands = bands;
  const int w = px.cols * ppc;
  px.values.assign(size_t(bands) * ppc * w, 0.0f);
  px.valid.assign(size_t(ppc) * w, 1);
  for (int b = 0; b < bands; ++b)
    for (int y = 0; y < ppc; ++y)
      for (int x = 0; x < w; ++x) px.values[(size_t(b) * ppc + y) * w + x] = v[size_t(x / ppc)][size_t(b)];
  return px;
}

int index_of(const std::vector<std::string>& names, const std::string& n) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return int(i);
  return -1;
}

}  // namespace

TEST(Features, CountAndNamesAgree) {
  const FeatureOptions o;
  BandLayout rgb = rgbn();
  rgb.roles.nir = -1;
  rgb.bands = 3;
  EXPECT_EQ(base_feature_count(rgbn(), o), int(base_feature_names(rgbn(), o).size()));
  EXPECT_EQ(base_feature_count(rgb, o), int(base_feature_names(rgb, o).size()));
  // NIR indices instead of the 5 colour invariants of an RGB image.
  EXPECT_EQ(base_feature_count(rgbn(), o), base_feature_count(rgb, o));
}

TEST(Features, UniformCellsGiveTheirColourAndIndices) {
  // Cell 0: vegetation-like (NIR high), cell 1: water-like (NIR low, green > NIR).
  const auto px = uniform_row({{{40, 120, 40, 200}}, {{20, 60, 90, 10}}}, 8);
  const FeatureOptions o;
  std::vector<float> vf;
  const cv::Mat f = row_features(px, rgbn(), o, &vf);
  ASSERT_EQ(f.rows, 2);
  ASSERT_EQ(f.cols, base_feature_count(rgbn(), o));
  const auto names = base_feature_names(rgbn(), o);
  EXPECT_FLOAT_EQ(vf[0], 1.0f);
  // Lab of the cell colour, computed independently through OpenCV on one pixel.
  cv::Mat one(1, 1, CV_32FC3, cv::Scalar(40 / 255.0, 120 / 255.0, 40 / 255.0));  // B,G,R
  cv::Mat lab;
  cv::cvtColor(one, lab, cv::COLOR_BGR2Lab);
  EXPECT_NEAR(f.at<float>(0, index_of(names, "L_mean")), lab.at<cv::Vec3f>(0, 0)[0] / 100.0f, 1e-5);
  EXPECT_NEAR(f.at<float>(0, index_of(names, "a_mean")), lab.at<cv::Vec3f>(0, 0)[1] / 100.0f, 1e-5);
  EXPECT_NEAR(f.at<float>(0, index_of(names, "L_std")), 0.0f, 1e-6);
  // NDVI = (NIR - R) / (NIR + R), NDWI = (G - NIR) / (G + NIR).
  EXPECT_NEAR(f.at<float>(0, index_of(names, "ndvi_mean")), (200.0f - 40) / (200 + 40), 1e-5);
  EXPECT_NEAR(f.at<float>(1, index_of(names, "ndvi_mean")), (10.0f - 20) / (10 + 20), 1e-5);
  EXPECT_NEAR(f.at<float>(1, index_of(names, "ndwi_mean")), (60.0f - 10) / (60 + 10), 1e-5);
  EXPECT_NEAR(f.at<float>(0, index_of(names, "nir_mean")), 200.0f / 255.0f, 1e-5);
  // A flat cell has no gradient inside; its LBP codes are all 255 (every neighbour >=
  // centre), the uniform pattern with 8 ones, except where the neighbour cell is darker.
  EXPECT_GT(f.at<float>(0, index_of(names, "lbp_8")), 0.5f);
}

TEST(Features, ColourInvariantsIgnoreBrightness) {
  // Cell 1 is cell 0 at half the brightness in every band (shade, exposure): its Lab and
  // value features differ, its chromaticity and normalised differences do not.
  BandLayout rgb = rgbn();
  rgb.roles.nir = -1;
  rgb.bands = 3;
  const auto px = uniform_row({{{160, 200, 80, 0}}, {{80, 100, 40, 0}}}, 8, 3);
  const FeatureOptions o;
  const cv::Mat f = row_features(px, rgb, o);
  const auto names = base_feature_names(rgb, o);
  ASSERT_EQ(f.cols, int(names.size()));
  const int cr = index_of(names, "chroma_r_mean"), cg = index_of(names, "chroma_g_mean");
  const int ngr = index_of(names, "ngrdi_mean"), nbr = index_of(names, "nbrdi_mean");
  ASSERT_GE(cr, 0);
  ASSERT_GE(nbr, 0);
  EXPECT_NEAR(f.at<float>(0, cr), 160.0f / 440, 1e-5);
  EXPECT_NEAR(f.at<float>(0, cg), 200.0f / 440, 1e-5);
  EXPECT_NEAR(f.at<float>(0, ngr), (200.0f - 160) / 360, 1e-5);
  EXPECT_NEAR(f.at<float>(0, nbr), (80.0f - 160) / 240, 1e-5);
  for (int k : {cr, cg, ngr, nbr}) EXPECT_NEAR(f.at<float>(1, k), f.at<float>(0, k), 1e-5) << names[size_t(k)];
  EXPECT_NEAR(f.at<float>(0, index_of(names, "ngrdi_std")), 0.0f, 1e-6);
  EXPECT_GT(f.at<float>(0, index_of(names, "L_mean")), f.at<float>(1, index_of(names, "L_mean")) + 0.1f);
  // Without them, and on an image with NIR (NDVI and NDWI instead), they are not there.
  FeatureOptions without;
  without.invariants = false;
  EXPECT_EQ(base_feature_count(rgb, without) + 5, base_feature_count(rgb, o));
  EXPECT_EQ(index_of(base_feature_names(rgb, without), "chroma_r_mean"), -1);
  EXPECT_EQ(index_of(base_feature_names(rgbn(), o), "chroma_r_mean"), -1);
}

TEST(Features, TextureSeparatesStripesFromFlat) {
  auto px = uniform_row({{{100, 100, 100, 100}}, {{100, 100, 100, 100}}}, 8);
  // Vertical stripes in cell 1: two bright pixel columns, two dark, ...
  const int w = px.cols * px.ppc;
  for (int b = 0; b < 4; ++b)
    for (int y = 0; y < px.ppc; ++y)
      for (int x = 8; x < 16; ++x)
        if ((x / 2) % 2 == 0) px.values[(size_t(b) * px.ppc + y) * w + x] = 220;
  const FeatureOptions o;
  const cv::Mat f = row_features(px, rgbn(), o);
  const auto names = base_feature_names(rgbn(), o);
  const int g = index_of(names, "grad_mean");
  // Cell 0 only sees the stripe edge along its right border (one pixel column in eight).
  EXPECT_GT(f.at<float>(1, g), 4 * f.at<float>(0, g));
  EXPECT_GT(f.at<float>(1, index_of(names, "L_std")), 0.1f);
  // Vertical stripes: horizontal gradients, orientation near 0 or 180 degrees -> bin 0.
  EXPECT_GT(f.at<float>(1, index_of(names, "grad_orient_0")), 0.5f);
}

TEST(Features, OrientationShapeIsTheSameForALineInAnyDirection) {
  // One 8 x 8 cell with a bright line two pixels wide: across the cell (rows 3-4), down it
  // (columns 3-4), then a cell with a 2 x 2 bright blob (gradients in every direction).
  auto cell = [](int kind) {
    auto px = uniform_row({{{60, 60, 60, 60}}}, 8);
    for (int b = 0; b < 4; ++b)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
          const bool on = kind == 0 ? (y == 3 || y == 4) : kind == 1 ? (x == 3 || x == 4)
                                                        : (x == 3 || x == 4) && (y == 3 || y == 4);
          if (on) px.values[(size_t(b) * 8 + y) * 8 + x] = 220;
        }
    return px;
  };
  const FeatureOptions o;
  const auto names = base_feature_names(rgbn(), o);
  const cv::Mat across = row_features(cell(0), rgbn(), o), down = row_features(cell(1), rgbn(), o);
  const cv::Mat blob = row_features(cell(2), rgbn(), o);
  ASSERT_EQ(across.cols, int(names.size()));
  const int peak = index_of(names, "grad_orient_peak"), beside = index_of(names, "grad_orient_beside_peak");
  const int perpendicular = index_of(names, "grad_orient_perpendicular");
  ASSERT_GE(peak, 0);
  ASSERT_GE(beside, 0);
  ASSERT_GE(perpendicular, 0);
  // The histogram tells the two directions apart (vertical gradients: bin 4 of 8; horizontal: bin 0) ...
  EXPECT_GT(across.at<float>(0, index_of(names, "grad_orient_4")), 0.5f);
  EXPECT_GT(down.at<float>(0, index_of(names, "grad_orient_0")), 0.5f);
  EXPECT_LT(down.at<float>(0, index_of(names, "grad_orient_4")), 0.1f);
  // ... its shape does not.
  for (int k : {peak, beside, perpendicular})
    EXPECT_NEAR(across.at<float>(0, k), down.at<float>(0, k), 1e-5) << names[size_t(k)];
  EXPECT_GT(across.at<float>(0, peak), 0.5f);
  EXPECT_LT(across.at<float>(0, perpendicular), 0.1f);
  // A blob has gradients in every direction: no bin holds half of them.
  EXPECT_LT(blob.at<float>(0, peak), 0.3f);
  // Without it, the three are not there.
  FeatureOptions without;
  without.orientation_shape = false;
  EXPECT_EQ(base_feature_count(rgbn(), without) + 3, base_feature_count(rgbn(), o));
  EXPECT_EQ(index_of(base_feature_names(rgbn(), without), "grad_orient_peak"), -1);
}

TEST(Features, InvalidPixelsAreIgnoredAndCounted) {
  auto px = uniform_row({{{40, 120, 40, 200}}}, 4);
  // Half the cell is invalid and holds a wildly different colour.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 2; ++x) {
      px.valid[size_t(y) * 4 + x] = 0;
      for (int b = 0; b < 4; ++b) px.values[(size_t(b) * 4 + y) * 4 + x] = 255;
    }
  std::vector<float> vf;
  const FeatureOptions o;
  const cv::Mat f = row_features(px, rgbn(), o, &vf);
  EXPECT_FLOAT_EQ(vf[0], 0.5f);
  const auto names = base_feature_names(rgbn(), o);
  EXPECT_NEAR(f.at<float>(0, index_of(names, "ndvi_mean")), (200.0f - 40) / 240.0f, 1e-5);
}

TEST(Features, GreyImageUsesOneBand) {
  BandLayout grey;
  grey.bands = 1;
  grey.roles.gray = 0;
  grey.scale = 1.0 / 65535.0;
  geo::CellRowPixels px;
  px.cols = 1;
  px.ppc = 4;
  px.bands = 1;
  px.values.assign(16, 32768.0f);
  px.valid.assign(16, 1);
  const FeatureOptions o;
  const cv::Mat f = row_features(px, grey, o);
  const auto names = base_feature_names(grey, o);
  EXPECT_EQ(f.cols, base_feature_count(grey, o));
  EXPECT_NEAR(f.at<float>(0, index_of(names, "a_mean")), 0.0f, 1e-3);  // grey: no chroma
  EXPECT_NEAR(f.at<float>(0, index_of(names, "V_mean")), 32768.0f / 65535.0f, 1e-4);
  EXPECT_EQ(index_of(names, "ndvi_mean"), -1);
  EXPECT_EQ(index_of(names, "chroma_r_mean"), -1);  // no colour, no colour invariants
}

TEST(Features, ContextIsTheMeanOfUsableNeighbours) {
  // 2 x 3 grid, one feature = cell index; cell 5 unusable.
  cv::Mat base(6, 1, CV_32F);
  for (int i = 0; i < 6; ++i) base.at<float>(i) = float(i);
  const std::vector<uint8_t> usable = {1, 1, 1, 1, 1, 0};
  const cv::Mat c = add_context(base, 2, 3, usable);
  ASSERT_EQ(c.cols, 2);
  EXPECT_FLOAT_EQ(c.at<float>(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(c.at<float>(0, 1), (1 + 3 + 4) / 3.0f);     // neighbours of (0,0)
  EXPECT_FLOAT_EQ(c.at<float>(4, 1), (0 + 1 + 2 + 3) / 4.0f); // (1,1) without cell 5
  EXPECT_FLOAT_EQ(c.at<float>(2, 1), (1 + 4) / 2.0f);         // (0,2) without cell 5
}

TEST(Features, CellImagesAreRgb) {
  const auto px = uniform_row({{{200, 100, 50, 0}}}, 4);
  const auto imgs = row_cell_images(px, rgbn());
  ASSERT_EQ(imgs.size(), 1u);
  EXPECT_EQ(imgs[0].type(), CV_8UC3);
  EXPECT_EQ(imgs[0].at<cv::Vec3b>(0, 0), cv::Vec3b(200, 100, 50));
}

namespace {
// Three rows of 3 cells of 8 x 8 grey-green pixels (a field); bright(x, y) in the
// 24 x 24-pixel window says which pixels are bright grey (road, roof).
struct Window {
  geo::CellRowPixels rows[3];
};
template <class Bright>
Window field_window(Bright bright) {
  Window w;
  const int ppc = 8;
  for (int r = 0; r < 3; ++r) {
    w.rows[r] = uniform_row({{{60, 90, 50, 160}}, {{60, 90, 50, 160}}, {{60, 90, 50, 160}}}, ppc);
    const int width = 3 * ppc;
    for (int y = 0; y < ppc; ++y)
      for (int x = 0; x < width; ++x)
        if (bright(x, r * ppc + y))
          for (int b = 0; b < 4; ++b) w.rows[r].values[(size_t(b) * ppc + y) * width + x] = b == 3 ? 150.0f : 200.0f;
  }
  return w;
}
float feature(const cv::Mat& f, int col, const std::string& name) {
  return f.at<float>(col, index_of(window_feature_names(rgbn()), name));
}
}  // namespace

TEST(Features, WindowCountAndNamesAgree) {
  EXPECT_EQ(window_feature_count(rgbn()), int(window_feature_names(rgbn()).size()));
  BandLayout grey;
  grey.bands = 1;
  grey.roles.gray = 0;
  EXPECT_EQ(window_feature_count(grey) + 5, window_feature_count(rgbn()));  // no NDVI
}

TEST(Features, WindowFeaturesSeparateARoadFromHouses) {
  // Road: a 2-pixel vertical bright line through the whole window. Houses: 2 x 2-pixel
  // bright blobs on a 4-pixel lattice (as many bright pixels per cell as the road has).
  const Window road = field_window([](int x, int) { return x == 11 || x == 12; });
  const Window houses = field_window([](int x, int y) { return x % 4 < 2 && y % 4 < 2; });
  const FeatureOptions o;
  const cv::Mat fr = window_features(&road.rows[0], road.rows[1], &road.rows[2], rgbn(), o);
  const cv::Mat fh = window_features(&houses.rows[0], houses.rows[1], &houses.rows[2], rgbn(), o);
  ASSERT_EQ(fr.rows, 3);
  ASSERT_EQ(fr.cols, window_feature_count(rgbn()));
  // The middle cell: the road survives the line opening, the blobs do not.
  EXPECT_GT(feature(fr, 1, "cell_line_excess"), 3 * feature(fh, 1, "cell_line_excess") + 0.01f);
  EXPECT_GT(feature(fr, 1, "cell_line_dominance"), feature(fh, 1, "cell_line_dominance"));
  // Small blobs are white top-hat pixels; a 2-pixel line is removed by the 3x3 opening
  // too, but with one direction: the gradients of the road are coherent.
  EXPECT_GT(feature(fh, 1, "cell_tophat_fraction"), 0.1f);
  EXPECT_GT(feature(fr, 1, "cell_coherence"), 0.9f);
  EXPECT_LT(feature(fh, 1, "cell_coherence"), 0.5f);
  // Percentiles and NDVI are per cell: the field cell left of the road has no bright
  // pixel, the road cell's 90th percentile is the road's lightness.
  EXPECT_LT(feature(fr, 0, "cell_L_p90"), feature(fr, 1, "cell_L_p90"));
  EXPECT_GT(feature(fr, 0, "cell_ndvi_p50"), 0.3f);
}

TEST(Features, WindowFeaturesAtTheImageEdgeUseWhatExists) {
  // No rows above and below (a one-row image): the features come from the row itself and
  // match those of a window whose missing rows are invalid pixels.
  const Window road = field_window([](int x, int) { return x == 11; });
  const FeatureOptions o;
  const cv::Mat alone = window_features(nullptr, road.rows[1], nullptr, rgbn(), o);
  geo::CellRowPixels none = road.rows[0];
  std::fill(none.valid.begin(), none.valid.end(), uint8_t(0));
  const cv::Mat padded = window_features(&none, road.rows[1], &none, rgbn(), o);
  ASSERT_EQ(alone.size(), padded.size());
  for (int c = 0; c < alone.cols; ++c) EXPECT_FLOAT_EQ(alone.at<float>(1, c), padded.at<float>(1, c)) << c;
  EXPECT_GT(feature(alone, 1, "win_L_mean"), feature(alone, 1, "cell_L_p10"));
}
