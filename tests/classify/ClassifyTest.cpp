// Integration tests of run_classify() on the real Haiti sample (samples/haiti).
#include "classify/Classify.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "classify/Labels.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Raster.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {
const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kLabels = std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson";

// The labels with split = 'train' / 'test' (ogr2ogr, as an analyst would filter them).
std::string split(const std::string& which) {
  static const std::string dir = test::temp_dir("haiti-split");
  const std::string out = dir + "/" + which + ".geojson";
  if (!test::file_exists(out)) {
    const auto r = test::run_shell("ogr2ogr -f GeoJSON -where \"split='" + which + "'\" " + test::shell_quote(out) +
                                   " " + test::shell_quote(kLabels));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return out;
}

ClassifyOptions haiti(const std::string& labels, const std::string& out_dir) {
  ClassifyOptions o;
  o.image = kImage;
  o.labels = labels;
  o.output = out_dir + "/heat.tif";
  return o;
}
}  // namespace

TEST(ClassifyHaiti, CrossValidatedAccuracyAboveFloor) {
  const std::string dir = test::temp_dir("haiti-cv");
  const ClassifyResult r = run_classify(haiti(kLabels, dir));
  ASSERT_TRUE(r.trained);
  // Floor 0.87: the cell-wise k-fold of the chosen (C, gamma) measures 89.2% (docs/experiments;
  // 93.8% when the two halves of the north-east fields, adjacent polygons, made one
  // region and the region folds chose a 10x narrower kernel). The cell-wise figure is
  // optimistic for a narrow kernel; 0.87 leaves room for OpenCV/libm differences across
  // machines and still fails when a feature group breaks.
  EXPECT_GE(r.cv.accuracy, 0.87) << r.summary;
  EXPECT_GE(r.cv.balanced_accuracy, 0.85) << r.summary;
  EXPECT_EQ(r.cv.folds, 5);
  // C and gamma are chosen on folds of whole labelled regions (the default).
  EXPECT_TRUE(r.cv.grouped);
  EXPECT_GT(r.cv.selection_accuracy, 0.5);
  EXPECT_LT(r.cv.selection_accuracy, r.cv.accuracy);  // a held-out region is harder
  // Labelled cells: about 16% of the 3200 cells with data, in the 6 fire-profile classes.
  EXPECT_GE(r.labelled_cells, 450);
  EXPECT_EQ(r.model_classes.size(), 6u);
  int confusion_total = 0;
  for (const auto& row : r.cv.confusion)
    for (int v : row) confusion_total += v;
  EXPECT_EQ(confusion_total, r.labelled_cells);
  EXPECT_TRUE(test::file_exists(dir + "/heat.tif"));
}

TEST(ClassifyHaiti, HoldOutRegionsAboveFloor) {
  // Train on the 'train' polygons and points, score on the 'test' ones: whole regions the
  // classifier never saw (no neighbour-context leakage across folds).
  const std::string dir = test::temp_dir("haiti-holdout");
  const ClassifyResult r = run_classify(haiti(split("train"), dir));
  const CellLabels test_labels = read_labels(split("test"), r.heat.grid, load_profile("fire"), LabelOptions{});
  int scored = 0, right = 0;
  for (size_t i = 0; i < test_labels.cell_class.size(); ++i) {
    if (test_labels.cell_class[i] < 0 || r.heat.heat[i] < 0) continue;
    ASSERT_EQ(r.cells.labelled[i], 0) << "a test cell was used for training";
    ++scored;
    right += r.heat.class_index[i] == test_labels.cell_class[i];
  }
  ASSERT_GE(scored, 150);
  const double accuracy = double(right) / scored;
  // Floor 0.86: measured 88.2% (150 of 170, docs/experiments; samples/haiti/eval_holdout.py
  // gives the same figure through the CLI; 91.8% before the road runs between roofs were
  // labelled). The test regions are spatially separate; most remaining errors are large
  // flat roofs and plazas of the test housing block called road. Without the window
  // features or with C/gamma chosen on single-cell folds the figure fell to 77-84%.
  EXPECT_GE(accuracy, 0.86) << right << " of " << scored;
  RecordProperty("holdout_accuracy", std::to_string(accuracy));
}

TEST(ClassifyHaiti, RegionFoldsChooseSmootherModelsThanCellFolds) {
  // Choosing C and gamma on single-cell folds rewards memorising a labelled polygon
  // (its cells share their window features); region folds do not. Both runs train on the
  // same 'train' labels; only the fold scheme differs.
  const std::string dir = test::temp_dir("haiti-folds");
  ClassifyOptions cells = haiti(split("train"), dir + "/c");
  cells.svm.region_folds = false;
  ClassifyOptions regions = haiti(split("train"), dir + "/r");
  std::filesystem::create_directories(dir + "/c");
  std::filesystem::create_directories(dir + "/r");
  const ClassifyResult rc = run_classify(cells);
  const ClassifyResult rr = run_classify(regions);
  EXPECT_FALSE(rc.cv.grouped);
  EXPECT_TRUE(rr.cv.grouped);
  EXPECT_DOUBLE_EQ(rc.cv.selection_accuracy, rc.cv.accuracy);
  // Smoother: a wider RBF kernel (measured gamma 0.000268 against 0.00268; C 30 against 3).
  EXPECT_LT(rr.cv.gamma, rc.cv.gamma);
  EXPECT_LT(rr.cv.selection_accuracy, rc.cv.selection_accuracy);
}

TEST(ClassifyHaiti, HeatRasterIsOnTheImagesCellGrid) {
  const std::string dir = test::temp_dir("haiti-grid");
  // The smaller 'test' label set: the grid does not depend on the labels, training it is cheap.
  const ClassifyResult r = run_classify(haiti(split("test"), dir));
  const geo::RasterInfo info = geo::describe_raster(kImage, geo::GridOptions{});
  const geo::HeatRaster back = geo::read_heat_raster(dir + "/heat.tif");
  EXPECT_EQ(back.grid.rows, info.grid.rows);
  EXPECT_EQ(back.grid.cols, info.grid.cols);
  EXPECT_DOUBLE_EQ(back.grid.origin_x, info.grid.origin_x);
  EXPECT_DOUBLE_EQ(back.grid.origin_y, info.grid.origin_y);
  EXPECT_DOUBLE_EQ(back.grid.cell_size_m, 40.0);
  // The profile's classes, then `unknown` for cells no label resembles.
  std::vector<std::string> names = load_profile("fire").class_names();
  names.push_back("unknown");
  EXPECT_EQ(back.class_names, names);
  const uint8_t unknown = uint8_t(names.size() - 1);
  ASSERT_EQ(back.heat.size(), r.heat.heat.size());
  int nodata = 0;
  for (size_t i = 0; i < back.heat.size(); ++i) {
    EXPECT_FLOAT_EQ(back.heat[i], r.heat.heat[i]);
    EXPECT_EQ(back.class_index[i], r.heat.class_index[i]);
    if (back.heat[i] < 0) {
      ++nodata;
      EXPECT_EQ(back.class_index[i], geo::kClassNoData);
    } else {
      EXPECT_LE(back.heat[i], 1.0f);
      // Heat is the profile's value of the class (--unknown-heat for unknown cells).
      EXPECT_FLOAT_EQ(back.heat[i], back.class_index[i] == unknown ? 0.8f
                                                                   : float(load_profile("fire").heat(back.class_index[i])));
      // Confidence is a probability, 1 on labelled cells.
      EXPECT_GT(r.confidence[i], 0.0f);
      EXPECT_LE(r.confidence[i], 1.0f);
    }
  }
  // 515 x 403 px of 5 m: the last column and row of cells are less than half inside.
  EXPECT_EQ(nodata, info.grid.rows + info.grid.cols - 1);
}

TEST(ClassifyHaiti, LabelledCellsKeepTheirLabel) {
  const std::string dir = test::temp_dir("haiti-keep");
  const ClassifyResult r = run_classify(haiti(split("test"), dir));
  const CellLabels l = read_labels(split("test"), r.heat.grid, load_profile("fire"), LabelOptions{});
  int checked = 0;
  for (size_t i = 0; i < l.cell_class.size(); ++i)
    if (l.cell_class[i] >= 0 && r.heat.heat[i] >= 0) {
      EXPECT_EQ(r.heat.class_index[i], l.cell_class[i]);
      EXPECT_EQ(r.cells.labelled[i], 1);
      ++checked;
    }
  EXPECT_EQ(checked, r.labelled_cells);
}

TEST(ClassifyHaiti, NothingIsWrittenWhenLabelsAreBad) {
  const std::string dir = test::temp_dir("haiti-bad");
  ClassifyOptions o = haiti(kLabels, dir);
  o.label_options.class_field = "kind";
  o.report = dir + "/report.json";
  o.model_out = dir + "/model.yml";
  EXPECT_THROW(run_classify(o), Error);
  EXPECT_TRUE(test::list_dir(dir).empty());
}

// The range and combination checks are the library's (classify::validate): run_classify
// refuses what `classify` refuses, with the same line, before reading anything.
TEST(ClassifyValidate, RefusesWhatTheCommandLineRefuses) {
  auto refused = [](const ClassifyOptions& o) {
    try {
      validate(o);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted";
    return std::string();
  };
  ClassifyOptions base;
  base.image = "/nonexistent/scene.tif";
  base.model_in = "/nonexistent/model.yml";
  base.output = "/nonexistent/heat.tif";
  EXPECT_NO_THROW(validate(base));
  ClassifyOptions o = base;
  o.features.max_pixels_per_cell = 129;
  EXPECT_EQ(refused(o), "classify: --max-pixels-per-cell must be from 1 to 128, or 0 for every pixel");
  o = base;
  o.grid.cell_size_m = 20000;
  EXPECT_NE(refused(o).find("classify: --cell-size 20.00 km is more than 10 km"), std::string::npos);
  o = base;
  o.table = "codes.csv";
  EXPECT_EQ(refused(o), "classify: --table applies to --landcover only (use --profile for labels)");
  o = base;
  o.landcover_options.reduce = Reduce::Max;
  EXPECT_EQ(refused(o), "classify: --reduce applies to --landcover only");
  o = base;
  o.model_in.clear();
  o.labels = "labels.geojson";
  o.label_options.class_map = "map.csv";
  o.label_options.class_field = "kind";
  EXPECT_EQ(refused(o), "classify: --class-map and --class-field exclude each other (the map names the fields)");
  o = base;
  o.forest.weight = 1.5;
  EXPECT_EQ(refused(o), "classify: --forest-weight must be in [0, 1]");
  o = base;
  o.forest.trees = 0;
  EXPECT_EQ(refused(o), "classify: --forest-trees must be from 1 to 10000");
  o = base;
  o.neighbour_weight = 1;
  EXPECT_EQ(refused(o), "classify: --neighbour-weight must be in [0, 1)");
  o = base;
  o.unknown_heat = 2;
  EXPECT_EQ(refused(o), "classify: --unknown-heat must be in [0, 1]");
  {
    const ScopedStage caller("run");  // a caller's open stage names the errors
    EXPECT_EQ(refused(o), "run: --unknown-heat must be in [0, 1]");
  }
  try {
    run_classify(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
  }
}
