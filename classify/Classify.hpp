#pragma once
// `heatcover classify` as a library call: cell features -> SVM (trained on hand labels,
// or loaded) -> class per cell -> heat by profile; or heat straight from a land-cover
// raster. Writes the heat GeoTIFF and the optional model, report and classified cells.
// All outputs are checked before any work and committed together at the end.
#include <optional>
#include <string>
#include <vector>

#include "classify/Calibration.hpp"
#include "classify/ClassesLayer.hpp"
#include "classify/Features.hpp"
#include "classify/Labels.hpp"
#include "classify/LandCover.hpp"
#include "classify/Svm.hpp"
#include "core/Progress.hpp"
#include "geo/HeatRaster.hpp"
#include "geo/Raster.hpp"

namespace heatcover::classify {

struct ClassifyOptions {
  std::string image;             // IMAGE (empty with --landcover)
  std::string labels;            // --labels LABELS (train)
  std::vector<std::string> more_labels;  // further --labels files, merged (conflicting cells dropped)
  LabelOptions label_options;    // --class-field, --labels-layer
  std::string model_in;          // --model MODEL (predict without labels)
  std::string cells;             // --cells CELLS from `tile`; empty = tile the image
  geo::GridOptions grid;         // --cell-size, -t_srs (when tiling here)
  std::optional<double> src_nodata;  // --src-nodata: as `tile` (geo::PixelReadOptions)
  std::string profile = "fire";  // --profile fire|flood|earthquake|FILE.csv
  double min_valid_fraction = 0.5;
  FeatureOptions features;
  SvmOptions svm;
  ForestOptions forest;          // --forest-weight, --forest-trees (classify/Calibration.hpp)
  // --neighbour-weight: the spatial step (smooth_with_neighbours, classify/Calibration.hpp)
  // before the recalibration map; 0 = none. Stored in the model.
  double neighbour_weight = 0.3;
  std::string before;            // --before PRE.tif: change features (classify/ChangeFeatures.hpp)
  std::string cnn_model;         // --cnn MODEL.onnx
  int cnn_input_size = 224;      // --cnn-size

  // Heat of a predicted cell: Argmax = the heat of the most probable class, Expected = the
  // sum over classes of p(class) x heat(class).
  enum class HeatFrom { Argmax, Expected };
  HeatFrom heat_from = HeatFrom::Argmax;  // --heat-from argmax|expected
  double unknown_heat = 0.8;     // --unknown-heat: heat of cells flagged unknown
  bool flag_unknown = true;      // --no-unknown turns the novelty test off
  std::string probabilities;     // --probabilities FILE.tif: one band per model class
  int suggest = 0;               // --suggest N: cells to label next
  std::string suggest_out;       // --suggest-out TODO.gpkg (classify/Suggest.hpp)

  std::string landcover;         // --landcover LC.tif
  std::string table = "worldcover";  // --table
  LandCoverOptions landcover_options;  // --reduce

  std::string output;            // -o HEAT.tif ("-" = stdout)
  std::string model_out;         // --save-model
  std::string report;            // --report REPORT.json
  std::string classes_out;       // --classes-out CELLS
  std::string classes_format;    // -of for --classes-out
  std::vector<std::string> creation_options;  // -co for the GeoTIFF
  bool overwrite = false;
  // --threads: feature rows read and computed in parallel (one GDAL dataset handle per
  // thread), OpenCV's training and prediction on as many threads (1: all on one thread);
  // outputs do not depend on it. 0 (the library default): one reader, OpenCV's own default.
  int threads = 0;
};

struct ClassifyResult {
  geo::HeatRaster heat;
  CellClasses cells;
  bool trained = false;                 // labels given (CV scores are meaningful)
  std::vector<std::string> model_classes;  // SVM label -> class name
  std::vector<int> labelled_per_class;     // per model class
  std::vector<int> predicted_per_class;    // per model class (all usable cells)
  // Labelled regions (one polygon, or one connected run of points or lines) per model
  // class, with region folds; empty otherwise.
  std::vector<int> regions_per_class;
  CrossValidation cv;
  Calibration calibration;              // region-fold scores of the calibrated classifier
  std::vector<float> confidence;        // rows*cols, probability of the chosen class; -1 no data
  std::vector<float> novelty;           // rows*cols, k-NN distance / threshold; -1 no data
  cv::Mat probabilities;                // usable cells x model classes (rows of usable_index)
  std::vector<int> usable_index;        // cell index of each probabilities row
  int unknown_cells = 0;
  std::vector<int> suggested;           // --suggest: cell indices, most needed first
  std::vector<std::string> suggested_reason;  // why each was chosen
  int unknown_row_min = -1, unknown_row_max = -1, unknown_col_min = -1, unknown_col_max = -1;
  double novelty_threshold = 0;
  std::vector<std::string> warnings;    // model not clearly better than chance, ...
  int usable_cells = 0;
  int labelled_cells = 0;
  int feature_count = 0;
  double seconds_features = 0, seconds_training = 0, seconds_total = 0;
  std::string summary;                  // the one-line summary for stderr
  FootprintCounts footprints;           // --footprints: what the rule kept and dropped
};

// The checks of the option values and their combinations (ranges, what excludes or needs
// what), one line each, Error(Usage) naming the open stage. run_classify calls it first.
void validate(const ClassifyOptions& options);

// Throws heatcover::Error; writes nothing when it throws.
ClassifyResult run_classify(const ClassifyOptions& options, const ProgressFn& progress = no_progress());

// The warnings of a classification: balanced fold accuracy below 1.5 / classes (not
// clearly better than chance), one class predicted for at least 95% of the cells, a class
// labelled in one region only (region folds never test it where it was not trained), or
// a class the folds find in fewer than half of its labelled cells (with what they read
// there instead): the classes whose heat the map is least sure of.
std::vector<std::string> model_warnings(const ClassifyResult& result, const ClassifyOptions& options);

// Features of every cell (the same path for training and prediction): base features
// (+ deep features) of every cell, then neighbour context. usable/valid_fraction get one
// entry per cell. threads: rows of cells on that many workers, each with its own reader
// (and network); the features do not depend on it. Exposed for tests.
struct CellFeatures {
  cv::Mat features;                  // rows*cols x D, CV_32F
  std::vector<float> valid_fraction;
  std::vector<uint8_t> usable;
  BandLayout layout;
  int cnn_dims = 0;
};
CellFeatures compute_cell_features(const std::string& image, const geo::CellGrid& grid,
                                   const FeatureOptions& features, double min_valid_fraction,
                                   const std::string& cnn_model, int cnn_input_size,
                                   const ProgressFn& progress,
                                   const std::optional<double>& src_nodata = std::nullopt,
                                   int threads = 1);

}  // namespace heatcover::classify
