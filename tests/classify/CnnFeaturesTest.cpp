// --cnn: deep features through OpenCV DNN, tested with a tiny ONNX network generated at
// test time by make_tiny_onnx.py (Debian python3-onnx). Registered only when CMake found a
// python3 that imports onnx (see tests/classify/CMakeLists.txt).
#include "classify/CnnFeatures.hpp"

#include <gtest/gtest.h>

#include "classify/Classify.hpp"
#include "core/Error.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;
using namespace heatcover::test;

namespace {
const std::string& tiny_onnx() {
  static const std::string path = [] {
    const std::string p = temp_dir("cnn") + "/tiny.onnx";
    const RunResult r = run_shell(shell_quote(HEATCOVER_PYTHON_ONNX) + " " +
                                  shell_quote(std::string(HEATCOVER_SOURCE_DIR) + "/tests/classify/make_tiny_onnx.py") +
                                  " " + shell_quote(p));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return path;
}
}  // namespace

TEST(CnnFeatures, TinyNetworkGivesOneRowPerCell) {
  CnnFeatures cnn(CnnOptions{tiny_onnx(), 32});
  std::vector<cv::Mat> imgs = {cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30)),
                               cv::Mat(8, 8, CV_8UC3, cv::Scalar(200, 180, 20)),
                               cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30))};
  const cv::Mat f = cnn.features(imgs);
  ASSERT_EQ(f.rows, 3);
  EXPECT_EQ(f.cols, 8);
  EXPECT_EQ(cnn.dims(), 8);
  EXPECT_EQ(cv::norm(f.row(0), f.row(2), cv::NORM_INF), 0.0);  // same image, same features
  EXPECT_GT(cv::norm(f.row(0), f.row(1), cv::NORM_INF), 1e-4);  // different images differ
}

TEST(CnnFeatures, MissingNetworkIsAnInputError) {
  try {
    CnnFeatures cnn(CnnOptions{"/no/such/net.onnx", 32});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
}

TEST(CnnFeatures, ClassifyWithCnnTrainsSavesAndReloads) {
  const std::string dir = temp_dir("cnn-haiti");
  ClassifyOptions o;
  o.image = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
  o.labels = std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson";
  o.output = dir + "/heat.tif";
  o.model_out = dir + "/model.yml";
  o.cnn_model = tiny_onnx();
  o.cnn_input_size = 32;
  const ClassifyResult r = run_classify(o);
  const FeatureOptions fo;
  BandLayout l;
  l.bands = 4;
  l.roles = {0, 1, 2, 3, -1, -1};
  // (handcrafted + deep) x context, then the window features.
  EXPECT_EQ(r.feature_count, 2 * (base_feature_count(l, fo) + 8) + window_feature_count(l));
  EXPECT_GE(r.cv.accuracy, 0.9);
  // Reuse without --cnn is refused; with it the run succeeds.
  ClassifyOptions p;
  p.image = o.image;
  p.model_in = o.model_out;
  p.output = dir + "/heat2.tif";
  EXPECT_THROW(run_classify(p), Error);
  p.cnn_model = tiny_onnx();
  const ClassifyResult back = run_classify(p);
  EXPECT_EQ(back.feature_count, r.feature_count);
}

TEST(CnnFeatures, DeepFeaturesAreIdenticalForAnyThreadCount) {
  // Each worker runs its own copy of the network on its rows of cells.
  const std::string image = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
  heatcover::geo::GridOptions g;
  const heatcover::geo::CellGrid grid = heatcover::geo::describe_raster(image, g).grid;
  const FeatureOptions fo;
  const CellFeatures one =
      compute_cell_features(image, grid, fo, 0.5, tiny_onnx(), 32, no_progress(), std::nullopt, 1);
  const CellFeatures three =
      compute_cell_features(image, grid, fo, 0.5, tiny_onnx(), 32, no_progress(), std::nullopt, 3);
  EXPECT_EQ(one.cnn_dims, 8);
  EXPECT_EQ(three.cnn_dims, 8);
  ASSERT_EQ(one.features.size(), three.features.size());
  EXPECT_EQ(cv::norm(one.features, three.features, cv::NORM_INF), 0.0);
}
