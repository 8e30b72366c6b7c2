#include "classify/Classify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <set>

#include <opencv2/core/utility.hpp>

#include "classify/CellsInput.hpp"
#include "classify/ChangeFeatures.hpp"
#include "classify/CnnFeatures.hpp"
#include "classify/HeatProfile.hpp"
#include "classify/ModelFile.hpp"
#include "classify/Report.hpp"
#include "classify/ShardFeatures.hpp"
#include "classify/Standardiser.hpp"
#include "classify/Suggest.hpp"
#include "core/CheckedFile.hpp"
#include "classify/VhrFeatures.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "core/RowPool.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {

// Sets OpenCV's thread count for the scope: 1 = sequential, 0 = leave it as it is.
class OpenCvThreads {
 public:
  explicit OpenCvThreads(int threads) : saved_(cv::getNumThreads()), set_(threads > 0) {
    if (set_) cv::setNumThreads(threads == 1 ? 0 : threads);
  }
  ~OpenCvThreads() {
    if (set_) cv::setNumThreads(saved_);
  }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;

 private:
  int saved_;
  bool set_;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * v);
  return buf;
}

// Every output target is checked before the work starts (nothing is written on a refusal).
std::vector<std::string> output_targets(const ClassifyOptions& o) {
  std::vector<std::string> t = {o.output};
  for (const std::string* p : {&o.model_out, &o.report, &o.classes_out, &o.probabilities, &o.suggest_out})
    if (!p->empty()) t.push_back(*p);
  int stdout_count = 0;
  for (const auto& x : t) stdout_count += x == "-";
  if (stdout_count > 1) fail(ExitCode::Usage, "", "only one output can go to stdout ('-')");
  for (size_t i = 0; i < t.size(); ++i)
    for (size_t j = i + 1; j < t.size(); ++j)
      if (t[i] == t[j] && t[i] != "-") fail(ExitCode::Usage, t[i], "used for two outputs");
  return t;
}

// The grid (info.grid) and, for a shard, the full grid it is a window of.
geo::RasterInfo choose_grid_info(const ClassifyOptions& o, const std::string& raster) {
  geo::GridOptions g = o.grid;
  // --src-nodata applies to the image (as in `tile`), not to a land-cover raster.
  geo::PixelReadOptions read;
  if (raster == o.image) read.src_nodata = o.src_nodata;
  geo::RasterInfo info = geo::describe_raster(raster, g, read);
  if (o.cells.empty()) return info;
  if (g.placement.has_lattice() || g.placement.has_window())
    fail(ExitCode::Usage, o.cells, "--cells brings its own grid: do not combine it with --grid-origin, --grid-crs, --grid-from, --srcwin or --projwin");
  // The grid CRS heatcover would choose for this raster, for cells stored in WGS84.
  info.grid = read_cell_grid(o.cells, info.grid);
  info.full_grid = info.grid;
  info.window = geo::GridWindow{0, 0, info.grid.cols, info.grid.rows};
  return info;
}

geo::CellGrid choose_grid(const ClassifyOptions& o, const std::string& raster) {
  return choose_grid_info(o, raster).grid;
}

void write_text(const std::string& text, const std::string& path, const std::string& display) {
  write_file_checked(path, text, display);
}

// Connected regions (8-neighbours) of labelled cells of one class and one polygon
// (area_of_cell, -1 for points and lines): one hand-drawn polygon or one run of road
// points each, the unit an analyst labels.
std::vector<int> labelled_regions(const std::vector<int>& label_of_cell, const std::vector<int>& area_of_cell,
                                  int rows, int cols) {
  std::vector<int> region(label_of_cell.size(), -1);
  int next = 0;
  std::vector<int> stack;
  for (int start = 0; start < rows * cols; ++start) {
    if (label_of_cell[size_t(start)] < 0 || region[size_t(start)] >= 0) continue;
    region[size_t(start)] = next;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int r = i / cols, c = i % cols;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
          const int j = rr * cols + cc;
          if (region[size_t(j)] >= 0 || label_of_cell[size_t(j)] != label_of_cell[size_t(i)] ||
              area_of_cell[size_t(j)] != area_of_cell[size_t(i)])
            continue;
          region[size_t(j)] = next;
          stack.push_back(j);
        }
    }
    ++next;
  }
  return region;
}

// The model --save-model writes.
ClassifierModel model_of(const CellFeatures& cf, const std::string& data_type, const FeatureOptions& fo,
                         int cnn_input_size, const std::string& profile, const std::vector<std::string>& classes,
                         const Standardiser& standardiser, const TrainedSvm& trained, const PairwiseModel& pairwise,
                         const NoveltyModel& novelty) {
  ClassifierModel m;
  m.layout = cf.layout;
  m.data_type = data_type;
  m.features = fo;
  m.cnn_dims = cf.cnn_dims;
  m.cnn_input_size = cnn_input_size;
  m.profile = profile;
  m.class_names = classes;
  m.standardiser = standardiser;
  m.c = trained.c;
  m.gamma = trained.gamma;
  m.pairwise = pairwise;
  m.novelty = novelty;
  return m;
}

// What the reported folds are made of.
std::string fold_kind(const ClassifyOptions& o) {
  if (o.svm.block_cells > 0) return "block";
  return o.svm.region_folds ? "region" : "cell";
}

}  // namespace

std::vector<std::string> model_warnings(const ClassifyResult& r, const ClassifyOptions& o) {
  std::vector<std::string> w;
  const int k = int(r.model_classes.size());
  if (r.trained && k >= 2) {
    const double chance = 1.0 / k;
    if (r.calibration.balanced_accuracy < 1.5 * chance)
      w.push_back("the model is not clearly better than chance: balanced " + fold_kind(o) + "-fold accuracy " +
                  percent(r.calibration.balanced_accuracy) + " with " + std::to_string(k) + " classes (chance " +
                  percent(chance) + "); label each class in more places, or with classes the image can tell apart");
  }
  long long predicted = 0;
  int top = 0;
  for (size_t c = 0; c < r.predicted_per_class.size(); ++c) {
    predicted += r.predicted_per_class[c];
    if (r.predicted_per_class[c] > r.predicted_per_class[size_t(top)]) top = int(c);
  }
  if (predicted >= 20 && k >= 2 && r.predicted_per_class[size_t(top)] >= 0.95 * double(predicted))
    w.push_back("the model predicts '" + r.model_classes[size_t(top)] + "' for " +
                percent(double(r.predicted_per_class[size_t(top)]) / double(predicted)) +
                " of the cells; label the other classes where the image shows them (more or different labels)");
  // Per class: what the folds say of the cells of each class.
  const auto& confusion = r.calibration.confusion;
  if (!r.trained || k < 2 || int(confusion.size()) != k) return w;
  for (int c = 0; c < k; ++c) {
    const std::string name = "'" + r.model_classes[size_t(c)] + "'";
    int labelled = 0;
    for (int v : confusion[size_t(c)]) labelled += v;
    if (labelled == 0) continue;
    if (size_t(c) < r.regions_per_class.size() && r.regions_per_class[size_t(c)] == 1) {
      w.push_back(name + " is labelled in one region only (" + std::to_string(labelled) +
                  " cells): the region folds cannot test it where it was not trained, and the map may miss it "
                  "elsewhere; label it in a second place (--suggest lists the likeliest cells first)");
      continue;
    }
    const int right = confusion[size_t(c)][size_t(c)];
    if (2 * right >= labelled) continue;
    int instead = c == 0 ? 1 : 0;
    for (int j = 0; j < k; ++j)
      if (j != c && confusion[size_t(c)][size_t(j)] > confusion[size_t(c)][size_t(instead)]) instead = j;
    w.push_back(fold_kind(o) + " folds find " + name + " in " + std::to_string(right) + " of its " +
                std::to_string(labelled) + " labelled cells (" + percent(double(right) / labelled) + "; " +
                std::to_string(confusion[size_t(c)][size_t(instead)]) + " read as '" +
                r.model_classes[size_t(instead)] + "'): its cells are the least reliable of the map; label it in "
                "more places and settings");
  }
  return w;
}

CellFeatures compute_cell_features(const std::string& image, const geo::CellGrid& grid,
                                   const FeatureOptions& fo, double min_valid_fraction,
                                   const std::string& cnn_model, int cnn_input_size,
                                   const ProgressFn& progress,
                                   const std::optional<double>& src_nodata, int threads) {
  const DefaultStage stage("classify");
  geo::PixelReadOptions read;
  read.max_pixels_per_cell = fo.max_pixels_per_cell;
  read.src_nodata = src_nodata;
  auto first_reader = std::make_shared<geo::CellPixelReader>(image, grid, read);
  CellFeatures out;
  out.layout.bands = first_reader->band_count();
  out.layout.roles = first_reader->roles();
  out.layout.scale = first_reader->scale();
  if (fo.vhr) out.layout.scale *= vhr_value_gain(image, std::max(0, out.layout.roles.gray >= 0 ? out.layout.roles.gray : out.layout.roles.red), out.layout.scale);
  std::unique_ptr<CnnFeatures> first_cnn;
  if (!cnn_model.empty()) first_cnn = std::make_unique<CnnFeatures>(CnnOptions{cnn_model, cnn_input_size});
  const int n = grid.rows * grid.cols;
  const int base_dims = base_feature_count(out.layout, fo);
  const int window_dims = fo.window ? window_feature_count(out.layout) : 0;
  // The pre-event image (--before) is read on the same grid with the same samples per cell.
  geo::PixelReadOptions pre_read = read;
  pre_read.max_pixels_per_cell = first_reader->pixels_per_cell();
  cv::Mat change(fo.change ? n : 0, change_feature_count(), CV_32F);
  std::vector<float> pre_valid(fo.change ? size_t(n) : 0, 0.0f);
  // Every row of cells writes its own rows of these (pre-sized, so the result does not
  // depend on which thread computed which row); the deep features' width is known only
  // after the network ran once, so they are kept per row and joined at the end.
  cv::Mat base(n, base_dims, CV_32F), window;
  if (fo.window) window.create(n, window_dims, CV_32F);
  std::vector<cv::Mat> deep_rows(first_cnn ? size_t(grid.rows) : 0);
  out.valid_fraction.assign(size_t(n), 0.0f);
  threads = std::max(1, std::min(threads, grid.rows));
  log_debug(std::to_string(threads) + (threads == 1 ? " thread" : " threads") + " for the cell features");

  // Rows of cells go to the workers in contiguous ranges (RowPool Ranges): the window
  // features need the rows above and below, which a worker keeps from one row to the next.
  struct Worker {
    std::shared_ptr<geo::CellPixelReader> reader, pre;
    std::unique_ptr<CnnFeatures> cnn;
    std::optional<geo::CellRowPixels> prev, cur, next;
    int last = -2;
    std::vector<float> vf, pre_vf;
  };
  RowPoolOptions pool;
  pool.threads = threads;
  pool.order = RowPoolOptions::Order::Ranges;
  run_rows<char>(
      grid.rows, pool,
      [&](int w) -> std::function<char(int)> {
        auto worker = std::make_shared<Worker>();
        if (w == 0) {
          worker->reader = first_reader;
          worker->cnn = std::move(first_cnn);
        } else {
          worker->reader = std::make_shared<geo::CellPixelReader>(image, grid, read);
          if (!cnn_model.empty()) worker->cnn = std::make_unique<CnnFeatures>(CnnOptions{cnn_model, cnn_input_size});
        }
        if (fo.change) worker->pre = std::make_shared<geo::CellPixelReader>(fo.before, grid, pre_read);
        return [worker, &grid, &out, &fo, &base, &window, &deep_rows, base_dims, window_dims, &image, &change,
                &pre_valid](int r) -> char {
          Worker& k = *worker;
          if (r == k.last + 1 && k.next) {
            k.prev = std::move(k.cur);
            k.cur = std::move(k.next);
          } else {
            k.prev.reset();
            if (fo.window && r > 0) k.prev = k.reader->read_row(r - 1);
            k.cur = k.reader->read_row(r);
          }
          k.next.reset();
          if (r + 1 < grid.rows && fo.window) k.next = k.reader->read_row(r + 1);
          k.last = r;
          const geo::CellRowPixels& px = *k.cur;
          const cv::Mat f = row_features(px, out.layout, fo, &k.vf);
          if (f.cols != base_dims)
            fail(ExitCode::Internal, image, "unexpected number of cell features");
          f.copyTo(base.rowRange(r * grid.cols, (r + 1) * grid.cols));
          if (k.cnn) deep_rows[size_t(r)] = k.cnn->features(row_cell_images(px, out.layout));
          if (fo.window) {
            const cv::Mat wf = window_features(k.prev ? &*k.prev : nullptr, px, k.next ? &*k.next : nullptr, out.layout, fo);
            if (wf.cols != window_dims)
              fail(ExitCode::Internal, image, "unexpected number of window features");
            wf.copyTo(window.rowRange(r * grid.cols, (r + 1) * grid.cols));
          }
          std::copy(k.vf.begin(), k.vf.end(), out.valid_fraction.begin() + size_t(r) * grid.cols);
          if (k.pre) {
            change_row_features(px, k.pre->read_row(r), out.layout, k.pre_vf)
                .copyTo(change.rowRange(r * grid.cols, (r + 1) * grid.cols));
            std::copy(k.pre_vf.begin(), k.pre_vf.end(), pre_valid.begin() + size_t(r) * grid.cols);
          }
          return 0;
        };
      },
      [](int, char&) {},
      [&](int rows_done) { report_progress(progress, double(rows_done) / grid.rows, "features"); });
  if (!deep_rows.empty()) {
    out.cnn_dims = deep_rows[0].cols;
    cv::Mat deep;
    cv::vconcat(deep_rows, deep);
    deep_rows.clear();
    cv::hconcat(base, deep, base);
  }
  out.usable.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    out.usable[size_t(i)] = out.valid_fraction[size_t(i)] >= min_valid_fraction - 1e-6 &&
                            (!fo.change || pre_valid[size_t(i)] >= min_valid_fraction - 1e-6);
  out.features = fo.context ? add_context(base, grid.rows, grid.cols, out.usable) : base;
  if (fo.window && !window.empty()) cv::hconcat(out.features, window, out.features);
  if (fo.change) cv::hconcat(out.features, change, out.features);
  report_progress(progress, 1.0, "features");
  return out;
}

void validate(const ClassifyOptions& o) {
  const DefaultStage stage("classify");
  if (o.output.empty()) fail(ExitCode::Usage, "", "an output heat raster is required (-o HEAT.tif)");
  geo::GridOptions grid = o.grid;
  geo::validate(grid);
  if (o.src_nodata && !std::isfinite(*o.src_nodata)) fail(ExitCode::Usage, "", "--src-nodata must be a finite number");
  if (o.features.max_pixels_per_cell < 0 || o.features.max_pixels_per_cell > 128)
    fail(ExitCode::Usage, "", "--max-pixels-per-cell must be from 1 to 128, or 0 for every pixel");
  if (!o.label_options.class_map.empty() && o.label_options.class_field != LabelOptions{}.class_field)
    fail(ExitCode::Usage, "", "--class-map and --class-field exclude each other (the map names the fields)");
  if (o.landcover.empty() && o.landcover_options.reduce != LandCoverOptions{}.reduce)
    fail(ExitCode::Usage, "", "--reduce applies to --landcover only");
  if (o.landcover.empty() && o.table != ClassifyOptions{}.table)
    fail(ExitCode::Usage, "", "--table applies to --landcover only (use --profile for labels)");
  if (o.threads < 0) fail(ExitCode::Usage, "", "--threads must be 1 or more");
  if (!o.landcover.empty()) {
    if (!o.labels.empty() || !o.model_in.empty() || !o.cnn_model.empty() || !o.model_out.empty() || !o.before.empty())
      fail(ExitCode::Usage, "", "--landcover needs no training: do not combine it with --labels, --model, --cnn, --before or --save-model");
    if (!o.image.empty())
      fail(ExitCode::Usage, "", "give either IMAGE (with --labels or --model) or --landcover, not both");
    if (!o.suggest_out.empty())
      fail(ExitCode::Usage, "", "--suggest needs a classifier (IMAGE with --labels or --model), not --landcover");
    if (!o.probabilities.empty())
      fail(ExitCode::Usage, "", "--probabilities needs a classifier (IMAGE with --labels or --model), not --landcover");
    return;
  }
  if (o.image.empty()) fail(ExitCode::Usage, "", "no IMAGE given (or use --landcover LC.tif)");
  if (o.labels.empty() == o.model_in.empty())
    fail(ExitCode::Usage, "", o.labels.empty() ? "give --labels LABELS to train, or --model MODEL to reuse a trained model"
                                                  : "give --labels or --model, not both");
  if (!o.model_in.empty() && !o.model_out.empty())
    fail(ExitCode::Usage, "", "--save-model needs --labels (the loaded model is already saved)");
  if (!(o.min_valid_fraction > 0 && o.min_valid_fraction <= 1))
    fail(ExitCode::Usage, "", "--min-valid must be in (0, 1]");
  if (o.svm.folds < 2 || o.svm.folds > 20) fail(ExitCode::Usage, "", "--folds must be between 2 and 20");
  if (!(o.forest.weight >= 0 && o.forest.weight <= 1)) fail(ExitCode::Usage, "", "--forest-weight must be in [0, 1]");
  if (!(o.neighbour_weight >= 0 && o.neighbour_weight < 1)) fail(ExitCode::Usage, "", "--neighbour-weight must be in [0, 1)");
  if (o.forest.trees < 1 || o.forest.trees > 10000) fail(ExitCode::Usage, "", "--forest-trees must be from 1 to 10000");
  if (o.forest.max_depth < 1 || o.forest.max_depth > 64 || o.forest.min_samples < 1)
    fail(ExitCode::Usage, "", "forest depth must be from 1 to 64 and its smallest split node 1 or more");
  if (!(o.unknown_heat >= 0 && o.unknown_heat <= 1)) fail(ExitCode::Usage, "", "--unknown-heat must be in [0, 1]");
  if (o.suggest < 0 || o.suggest > 100000) fail(ExitCode::Usage, "", "--suggest must be from 1 to 100000");
  if ((o.suggest > 0) != !o.suggest_out.empty())
    fail(ExitCode::Usage, "", "--suggest N and --suggest-out TODO.gpkg go together");
  if (!o.more_labels.empty() && o.labels.empty()) fail(ExitCode::Usage, "", "--labels is empty");
  if (o.label_options.footprints.enabled && o.labels.empty())
    fail(ExitCode::Usage, "", "--footprints, --footprint-min-share and --open-class need --labels FOOTPRINTS");
  if (!(o.label_options.footprints.min_share > 0 && o.label_options.footprints.min_share <= 1))
    fail(ExitCode::Usage, "", "--footprint-min-share must be in (0, 1]");
  if (!o.suggest_out.empty() && o.suggest_out == "-")
    fail(ExitCode::Usage, "", "--suggest-out needs a file name (not '-')");
  if (!o.probabilities.empty() && o.probabilities == "-")
    fail(ExitCode::Usage, "", "--probabilities needs a file name (not '-')");
}

ClassifyResult run_classify(const ClassifyOptions& o, const ProgressFn& progress) {
  const ScopedStage stage("classify");
  const auto t0 = Clock::now();
  geo::init_gdal();
  validate(o);
  // OpenCV's own threads (SVM training and prediction) follow --threads too.
  const OpenCvThreads opencv_threads(o.threads);
  const std::vector<std::string> targets = output_targets(o);
  for (const auto& t : targets) check_writable_target(t, o.overwrite);
  if (!o.classes_out.empty()) classes_driver_for(o.classes_out, o.classes_format);
  if (!o.suggest_out.empty()) classes_driver_for(o.suggest_out, "");

  ClassifyResult res;
  std::optional<HeatProfile> profile;
  std::string report_text;
  std::unique_ptr<ClassifierModel> model_to_save;

  if (!o.landcover.empty()) {
    const LandCoverTable table = load_landcover_table(o.table);
    const geo::CellGrid grid = choose_grid(o, o.landcover);
    LandCoverOptions lo = o.landcover_options;
    lo.min_valid_fraction = o.min_valid_fraction;
    res.heat = heat_from_landcover(o.landcover, grid, table, lo, scaled(progress, 0.0, 0.9));
    res.cells.grid = grid;
    res.cells.class_names = res.heat.class_names;
    res.cells.class_index = res.heat.class_index;
    res.cells.heat = res.heat.heat;
    res.cells.labelled.assign(res.heat.heat.size(), 0);
    res.cells.valid_fraction.clear();
    for (float h : res.heat.heat) res.usable_cells += h >= 0;
    res.model_classes = res.heat.class_names;
    res.predicted_per_class.assign(res.model_classes.size(), 0);
    for (size_t i = 0; i < res.heat.heat.size(); ++i)
      if (res.heat.heat[i] >= 0) ++res.predicted_per_class[res.heat.class_index[i]];
    res.summary = std::to_string(res.usable_cells) + " of " + std::to_string(grid.cell_count()) +
                  " cells from land cover " + o.landcover + " (table " + table.name + ", " +
                  reduce_name(lo.reduce) + ")";
  } else {
    profile = load_profile(o.profile);
    std::optional<ClassifierModel> loaded;
    FeatureOptions fo = o.features;
    if (!o.model_in.empty()) {
      loaded = load_model(o.model_in);
      fo = loaded->features;
      if (loaded->cnn_dims > 0 && o.cnn_model.empty())
        fail(ExitCode::Usage, o.model_in, "the model uses deep features: give the same --cnn MODEL.onnx");
      if (loaded->cnn_dims == 0 && !o.cnn_model.empty())
        fail(ExitCode::Usage, o.model_in, "the model was trained without --cnn; drop --cnn");
      for (const auto& name : loaded->class_names)
        if (profile->index_of(name) < 0)
          fail(ExitCode::Data, o.model_in,
               "the model predicts class '" + name + "', which the " + profile->name +
                   " profile does not know (known: " + profile->known_classes() + ")");
    }
    const geo::RasterInfo grid_info = choose_grid_info(o, o.image);
    fo = prepare_image_features(fo, grid_info, o.before, o.model_in);  // VHR, --before
    const geo::CellGrid& grid = grid_info.grid;
    const size_t n = size_t(grid.rows) * grid.cols;

    // Labels first: bad labels fail before the (slower) feature pass.
    std::optional<CellLabels> labels;
    if (!o.labels.empty()) {
      LabelOptions lo = o.label_options;
      labels = read_labels(o.labels, grid, *profile, lo);
      res.footprints = labels->footprints;
      // Further label files (e.g. filled --suggest-out layers): a cell two files give
      // different classes is dropped, as within one file.
      int conflicts = 0;
      int area_offset = labels->features;  // polygons of further files are other polygons
      for (const auto& more : o.more_labels) {
        const CellLabels extra = read_labels(more, grid, *profile, lo);
        for (size_t i = 0; i < n; ++i) {
          const int c = extra.cell_class[i];
          if (c < 0 || labels->cell_class[i] == c) continue;
          if (labels->cell_class[i] < 0) {
            labels->cell_class[i] = c;
            labels->cell_area[i] = extra.cell_area[i] >= 0 ? extra.cell_area[i] + area_offset : -1;
          } else {
            labels->cell_class[i] = -2;  // conflict
            ++conflicts;
          }
        }
        area_offset += extra.features;
      }
      for (size_t i = 0; i < n; ++i)
        if (labels->cell_class[i] < 0) {
          labels->cell_class[i] = -1;
          labels->cell_area[i] = -1;
        }
      if (conflicts)
        log_warning(std::to_string(conflicts) + " cells have different classes in different --labels files and were ignored");
    }

    const auto tf = Clock::now();
    const int cnn_size = loaded ? (loaded->cnn_input_size > 0 ? loaded->cnn_input_size : o.cnn_input_size) : o.cnn_input_size;
    // A shard's features are computed with its neighbour cells (classify/ShardFeatures.hpp);
    // with the spatial step, those of the ring of cells around it too, whose probabilities
    // its border cells are averaged with (as in the one-shot run).
    const double neighbour_weight = loaded ? loaded->pairwise.neighbour_weight : o.neighbour_weight;
    geo::GridWindow ring_window = grid_info.window;
    CellFeatures ring_cf = compute_window_features(o.image, grid_info, fo, o.min_valid_fraction, o.cnn_model, cnn_size,
                                                   scaled(progress, 0.0, labels ? 0.3 : 0.9), o.src_nodata, o.threads,
                                                   neighbour_weight > 0 ? 1 : 0, &ring_window);
    const bool has_ring = ring_window.cols != grid_info.window.cols || ring_window.rows != grid_info.window.rows;
    CellFeatures cf = has_ring ? cut_features(ring_cf, ring_window, grid_info.window) : std::move(ring_cf);
    res.seconds_features = seconds_since(tf);
    res.feature_count = cf.features.cols;
    for (uint8_t u : cf.usable) res.usable_cells += u;
    // A shard at the edge of the scene may hold no usable cell: with a model it gets an
    // all-no-data heat raster (its part of the mosaic), not an error.
    const bool empty_shard = res.usable_cells == 0 && !o.model_in.empty() && grid_info.window.cols > 0 &&
                             (o.grid.placement.has_window());
    if (res.usable_cells == 0 && !empty_shard)
      fail(ExitCode::Data, o.image, "no cell has enough valid pixels (valid_fraction >= " +
                                               std::to_string(o.min_valid_fraction) + ")");
    if (empty_shard) log_warning(o.image + ": no cell of this window has enough valid pixels; its heat is all no-data");

    Standardiser standardiser;
    PairwiseModel pairwise;
    NoveltyModel novelty;
    std::vector<int> profile_of_label;  // SVM label -> profile index
    std::vector<int> label_of_cell(n, -1);
    if (labels) {
      // SVM labels are the profile classes that occur in the labels, in profile order.
      std::vector<int> per_profile(profile->entries.size(), 0);
      int dropped = 0;
      for (size_t i = 0; i < n; ++i) {
        if (labels->cell_class[i] < 0) continue;
        if (!cf.usable[i]) {
          ++dropped;
          continue;
        }
        ++per_profile[size_t(labels->cell_class[i])];
      }
      if (dropped)
        log_warning(o.labels + ": " + std::to_string(dropped) +
                               " labelled cells have too few valid pixels and were ignored");
      std::vector<int> label_of_profile(profile->entries.size(), -1);
      for (size_t k = 0; k < per_profile.size(); ++k)
        if (per_profile[k] > 0) {
          label_of_profile[k] = int(profile_of_label.size());
          profile_of_label.push_back(int(k));
          res.model_classes.push_back(profile->entries[k].name);
          res.labelled_per_class.push_back(per_profile[k]);
        }
      if (profile_of_label.size() < 2) {
        std::string present = res.model_classes.empty() ? "none" : res.model_classes[0];
        fail(ExitCode::Data, o.labels,
             "labels cover fewer than 2 classes (" + present + ") inside the image; a classifier needs at least 2");
      }
      std::vector<int> train_cells, y;
      for (size_t i = 0; i < n; ++i)
        if (labels->cell_class[i] >= 0 && cf.usable[i]) {
          train_cells.push_back(int(i));
          label_of_cell[i] = label_of_profile[size_t(labels->cell_class[i])];
          y.push_back(label_of_cell[i]);
        }
      res.labelled_cells = int(train_cells.size());
      cv::Mat x(int(train_cells.size()), cf.features.cols, CV_32F);
      for (size_t i = 0; i < train_cells.size(); ++i) cf.features.row(train_cells[i]).copyTo(x.row(int(i)));
      standardiser = Standardiser::fit(x);
      // Cross-validation folds by spatial blocks of cells (see SvmOptions::block_cells).
      std::vector<int> blocks;
      if (o.svm.region_folds && o.svm.block_cells <= 0) {
        blocks = labelled_regions(label_of_cell, labels->cell_area, grid.rows, grid.cols);
        std::vector<int> per_train;
        std::vector<std::set<int>> regions(profile_of_label.size());
        for (int i : train_cells) {
          per_train.push_back(blocks[size_t(i)]);
          regions[size_t(label_of_cell[size_t(i)])].insert(blocks[size_t(i)]);
        }
        blocks = per_train;
        for (const auto& set : regions) res.regions_per_class.push_back(int(set.size()));
      } else if (o.svm.block_cells > 0)
        for (int i : train_cells) {
          const int r = i / grid.cols, c = i % grid.cols;
          blocks.push_back((r / o.svm.block_cells) * (grid.cols / o.svm.block_cells + 1) + c / o.svm.block_cells);
        }
      const auto tt = Clock::now();
      const TrainedSvm trained = train_svm(standardiser.apply(x), y, int(profile_of_label.size()), o.svm, &res.cv,
                                           scaled(progress, 0.3, 0.9), blocks.empty() ? nullptr : &blocks);
      const cv::Mat xs = standardiser.apply(x);
      // The neighbours of the labelled cells, for the spatial step's calibration.
      SpatialContext spatial;
      spatial.weight = o.neighbour_weight;
      if (spatial.weight > 0) {
        std::vector<int> row_of_cell(n, -1), context_cells;
        for (int i : train_cells) {
          std::vector<int> nb;
          for (int j : usable_neighbours(i, grid.rows, grid.cols, cf.usable)) {
            if (row_of_cell[size_t(j)] < 0) {
              row_of_cell[size_t(j)] = int(context_cells.size());
              context_cells.push_back(j);
            }
            nb.push_back(row_of_cell[size_t(j)]);
          }
          spatial.neighbours.push_back(nb);
        }
        cv::Mat cx(int(context_cells.size()), cf.features.cols, CV_32F);
        for (size_t k = 0; k < context_cells.size(); ++k) cf.features.row(context_cells[k]).copyTo(cx.row(int(k)));
        spatial.x = standardiser.apply(cx);
      }
      pairwise = train_calibrated(xs, y, int(profile_of_label.size()), trained.c, trained.gamma, o.svm.balance_classes,
                             trained.fold, trained.folds, &res.calibration, o.forest, &spatial,
                             o.svm.pair_weights);
      novelty = fit_novelty(xs, trained.fold, 5, 0.99, fisher_weights(xs, y, int(profile_of_label.size())));
      res.seconds_training = seconds_since(tt);
      res.trained = true;
      if (!o.model_out.empty())
        model_to_save = std::make_unique<ClassifierModel>(model_of(cf, grid_info.data_type, fo, cf.cnn_dims ? o.cnn_input_size : 0,
                                                                   profile->name, res.model_classes, standardiser, trained,
                                                                   pairwise, novelty));
    } else {
      check_compatible(*loaded, cf.layout, o.model_in, o.image);
      if (loaded->standardiser.dims() != cf.features.cols)
        fail(ExitCode::Data, o.model_in,
             "the model expects " + std::to_string(loaded->standardiser.dims()) + " features, the image gives " +
                 std::to_string(cf.features.cols) + " (different --cnn network?)");
      standardiser = loaded->standardiser;
      pairwise = loaded->pairwise;
      novelty = loaded->novelty;
      res.model_classes = loaded->class_names;
      for (const auto& name : res.model_classes) profile_of_label.push_back(profile->index_of(name));
      res.labelled_per_class.assign(res.model_classes.size(), 0);
    }

    // Predict every usable cell; labelled cells keep the analyst's class.
    std::vector<int> usable_cells;
    for (size_t i = 0; i < n; ++i)
      if (cf.usable[i]) usable_cells.push_back(int(i));
    cv::Mat xu(int(usable_cells.size()), cf.features.cols, CV_32F);
    for (size_t i = 0; i < usable_cells.size(); ++i) cf.features.row(usable_cells[i]).copyTo(xu.row(int(i)));
    const auto tp = Clock::now();
    // Standardised features, probabilities and novelty distances row by row, in blocks
    // of rows on OpenCV's threads (each row's values do not depend on the blocks).
    const int n_usable = int(usable_cells.size());
    res.probabilities = cv::Mat(n_usable, pairwise.classes, CV_32F, cv::Scalar(0));
    std::vector<float> distance(size_t(n_usable), 0.0f);
    constexpr int kPredictBlock = 2048;
    // With the spatial step the map comes after it (below).
    const bool spatial_step = pairwise.neighbour_weight > 0;
    cv::parallel_for_(cv::Range(0, (n_usable + kPredictBlock - 1) / kPredictBlock), [&](const cv::Range& blocks) {
      for (int b = blocks.start; b < blocks.end; ++b) {
        const int r0 = b * kPredictBlock, r1 = std::min(n_usable, r0 + kPredictBlock);
        const cv::Mat xs = standardiser.apply(xu.rowRange(r0, r1));
        pairwise.probabilities(xs, !spatial_step).copyTo(res.probabilities.rowRange(r0, r1));
        const std::vector<float> d = novelty.distance(xs);
        std::copy(d.begin(), d.end(), distance.begin() + r0);
      }
    });
    if (spatial_step) {
      std::vector<int> row_of_cell(n, -1);
      for (int j = 0; j < n_usable; ++j) row_of_cell[size_t(usable_cells[size_t(j)])] = j;
      std::vector<std::vector<int>> nb(static_cast<size_t>(n_usable));
      cv::Mat source = res.probabilities;
      if (!has_ring) {
        for (int j = 0; j < n_usable; ++j)
          for (int c : usable_neighbours(usable_cells[size_t(j)], grid.rows, grid.cols, cf.usable))
            nb[size_t(j)].push_back(row_of_cell[size_t(c)]);
      } else {
        // A shard: the neighbours on the ring grid, in the order usable_neighbours gives
        // them, the ring's cells predicted here (rows after the shard's own).
        const int rc = ring_window.cols, dr = grid_info.window.row_off - ring_window.row_off,
                  dc = grid_info.window.col_off - ring_window.col_off;
        std::vector<int> row_of_ring(ring_cf.usable.size(), -1), ring_cells;
        for (size_t i = 0; i < n; ++i)
          row_of_ring[size_t((int(i) / grid.cols + dr) * rc + int(i) % grid.cols + dc)] = row_of_cell[i];
        for (int j = 0; j < n_usable; ++j) {
          const int i = usable_cells[size_t(j)];
          const int ri = (i / grid.cols + dr) * rc + i % grid.cols + dc;
          for (int c : usable_neighbours(ri, ring_window.rows, rc, ring_cf.usable)) {
            if (row_of_ring[size_t(c)] < 0) {
              row_of_ring[size_t(c)] = n_usable + int(ring_cells.size());
              ring_cells.push_back(c);
            }
            nb[size_t(j)].push_back(row_of_ring[size_t(c)]);
          }
        }
        if (!ring_cells.empty()) {
          cv::Mat xr(int(ring_cells.size()), ring_cf.features.cols, CV_32F);
          for (size_t k = 0; k < ring_cells.size(); ++k) ring_cf.features.row(ring_cells[k]).copyTo(xr.row(int(k)));
          cv::vconcat(res.probabilities, pairwise.probabilities(standardiser.apply(xr), false), source);
        }
      }
      res.probabilities = smooth_with_neighbours(res.probabilities, source, nb, pairwise.neighbour_weight);
      pairwise.confidence_map.apply(res.probabilities);
    }
    res.usable_index = usable_cells;
    const double seconds_prediction = seconds_since(tp);
    res.novelty_threshold = novelty.threshold;
    const int n_model = int(res.model_classes.size());
    res.heat.grid = grid;
    res.heat.heat.assign(n, geo::kHeatNoData);
    res.heat.class_index.assign(n, geo::kClassNoData);
    res.heat.class_names = profile->class_names();
    // Cells flagged unknown get the index after the profile's classes.
    const int unknown_index = int(res.heat.class_names.size());
    if (o.flag_unknown) res.heat.class_names.push_back("unknown");
    res.confidence.assign(n, geo::kHeatNoData);
    res.novelty.assign(n, geo::kHeatNoData);
    res.cells.labelled.assign(n, 0);
    res.predicted_per_class.assign(res.model_classes.size(), 0);
    for (size_t j = 0; j < usable_cells.size(); ++j) {
      const size_t i = size_t(usable_cells[j]);
      const float* p = res.probabilities.ptr<float>(int(j));
      int label = int(std::max_element(p, p + n_model) - p);
      ++res.predicted_per_class[size_t(label)];
      res.novelty[i] = novelty.threshold > 0 ? float(distance[j] / novelty.threshold) : 0.0f;
      if (label_of_cell[i] >= 0) {
        label = label_of_cell[i];
        res.cells.labelled[i] = 1;
        const int pi = profile_of_label[size_t(label)];
        res.heat.class_index[i] = uint8_t(pi);
        res.heat.heat[i] = float(profile->heat(pi));
        res.confidence[i] = 1.0f;
        continue;
      }
      res.confidence[i] = p[label];
      if (o.flag_unknown && double(distance[j]) > novelty.threshold) {
        res.heat.class_index[i] = uint8_t(unknown_index);
        res.heat.heat[i] = float(o.unknown_heat);
        ++res.unknown_cells;
        const int r = int(i) / grid.cols, c = int(i) % grid.cols;
        if (res.unknown_cells == 1) {
          res.unknown_row_min = res.unknown_row_max = r;
          res.unknown_col_min = res.unknown_col_max = c;
        }
        res.unknown_row_min = std::min(res.unknown_row_min, r);
        res.unknown_row_max = std::max(res.unknown_row_max, r);
        res.unknown_col_min = std::min(res.unknown_col_min, c);
        res.unknown_col_max = std::max(res.unknown_col_max, c);
        continue;
      }
      const int pi = profile_of_label[size_t(label)];
      res.heat.class_index[i] = uint8_t(pi);
      if (o.heat_from == ClassifyOptions::HeatFrom::Expected) {
        double h = 0;
        for (int k = 0; k < n_model; ++k) h += double(p[k]) * profile->heat(profile_of_label[size_t(k)]);
        res.heat.heat[i] = float(std::clamp(h, 0.0, 1.0));
      } else {
        res.heat.heat[i] = float(profile->heat(pi));
      }
    }
    res.heat.confidence = res.confidence;
    res.heat.novelty = res.novelty;
    if (o.suggest > 0) {
      int second_place_chosen = 0;
      SuggestCandidates sc;
      sc.usable = cf.usable;
      sc.labelled = res.cells.labelled;
      sc.unknown.assign(n, 0);
      for (size_t i = 0; i < n; ++i) sc.unknown[i] = o.flag_unknown && res.heat.class_index[i] == unknown_index;
      sc.confidence = res.confidence;
      // A class labelled in one region only (model_warnings asks for a second place of
      // it): the cells likeliest to be it, away from its labels, first.
      const SecondPlace second = second_place_scores(grid, label_of_cell, res.probabilities, res.usable_index,
                                                     res.regions_per_class);
      if (second.classes > 0) {
        sc.second_place = second.score;
        sc.second_place_count = std::min(o.suggest / 2, std::max(1, o.suggest / 10) * second.classes);
      }
      res.suggested = suggest_cells(grid, sc, o.suggest, &second_place_chosen);
      res.suggested_reason = suggestion_reasons(res.suggested, second_place_chosen, sc, second, res.model_classes);
    }
    res.cells.grid = grid;
    res.cells.class_names = res.heat.class_names;
    res.cells.class_index = res.heat.class_index;
    res.cells.heat = res.heat.heat;
    res.cells.valid_fraction = cf.valid_fraction;
    res.cells.confidence = res.confidence;

    res.summary = std::to_string(res.usable_cells) + " cells, " + std::to_string(res.feature_count) +
                  " features";
    if (res.trained) {
      char cg[96];
      std::snprintf(cg, sizeof cg, "C=%g gamma=%.3g", res.cv.c, res.cv.gamma);
      char ece[64];
      std::snprintf(ece, sizeof ece, "calibration error %.3f", res.calibration.mean_bin_gap);
      res.summary += ", " + std::to_string(res.labelled_cells) + " labelled in " +
                     std::to_string(res.model_classes.size()) + " classes, " + fold_kind(o) +
                     "-fold accuracy " + percent(res.calibration.accuracy) + " (balanced " +
                     percent(res.calibration.balanced_accuracy) + ", " + std::to_string(res.calibration.folds) +
                     " folds), cell CV " + percent(res.cv.accuracy) + " (balanced " +
                     percent(res.cv.balanced_accuracy) + "), " + ece + ", " + cg;
      if (pairwise.forest && pairwise.forest_weight > 0) {
        char fw[96];
        std::snprintf(fw, sizeof fw, ", forest of %d trees (weight %g)", o.forest.trees, pairwise.forest_weight);
        res.summary += fw;
      }
      if (pairwise.neighbour_weight > 0) {
        char nw[64];
        std::snprintf(nw, sizeof nw, ", neighbour weight %g", pairwise.neighbour_weight);
        res.summary += nw;
      }
    } else {
      res.summary += ", model " + o.model_in;
    }
    if (o.flag_unknown) {
      res.summary += ", " + std::to_string(res.unknown_cells) + " unknown";
      if (res.unknown_cells > 0)
        res.summary += " (rows " + std::to_string(res.unknown_row_min) + "-" + std::to_string(res.unknown_row_max) +
                       ", cols " + std::to_string(res.unknown_col_min) + "-" + std::to_string(res.unknown_col_max) + ")";
    }
    char phases[200];
    std::snprintf(phases, sizeof phases, "phases: features %.2f s, training %.2f s, prediction %.2f s",
                  res.seconds_features, res.seconds_training, seconds_prediction);
    log_debug(phases);
    res.warnings = model_warnings(res, o);
    for (const auto& w : res.warnings) log_warning(w);
  }
  res.seconds_total = seconds_since(t0);

  // Secondary outputs go to temporary files first; the heat raster is written (and
  // committed) next, then the others are renamed into place.
  std::vector<std::unique_ptr<AtomicOutput>> pending;
  if (model_to_save) {
    pending.push_back(std::make_unique<AtomicOutput>(o.model_out, o.overwrite));
    save_model(*model_to_save, pending.back()->temp_path(), o.model_out);
  }
  if (!o.classes_out.empty()) {
    pending.push_back(std::make_unique<AtomicOutput>(o.classes_out, o.overwrite));
    ClassesLayerOptions co;
    co.format = o.classes_format;
    co.overwrite = o.overwrite;
    write_cell_classes_to(res.cells, pending.back()->temp_path(), o.classes_out, co);
  }
  if (!o.suggest_out.empty()) {
    pending.push_back(std::make_unique<AtomicOutput>(o.suggest_out, o.overwrite));
    std::vector<std::string> predicted;
    std::vector<float> conf;
    std::vector<uint8_t> unknown;
    // The guess of each suggested cell: its most probable class.
    std::vector<int> row_of(size_t(res.heat.grid.cell_count()), -1);
    for (size_t j = 0; j < res.usable_index.size(); ++j) row_of[size_t(res.usable_index[j])] = int(j);
    for (int i : res.suggested) {
      const float* p = res.probabilities.ptr<float>(row_of[size_t(i)]);
      const int k = int(std::max_element(p, p + res.probabilities.cols) - p);
      predicted.push_back(res.model_classes[size_t(k)]);
      conf.push_back(p[k]);
      unknown.push_back(res.heat.class_names[res.heat.class_index[size_t(i)]] == "unknown");
    }
    SuggestLayerOptions so;
    so.crs_from = o.labels;
    write_suggestions_to(res.heat.grid, res.suggested, predicted, conf, unknown, res.suggested_reason,
                         pending.back()->temp_path(), o.suggest_out, so);
  }
  if (!o.probabilities.empty()) {
    pending.push_back(std::make_unique<AtomicOutput>(o.probabilities, o.overwrite));
    std::vector<std::vector<float>> bands(res.model_classes.size(),
                                          std::vector<float>(size_t(res.heat.grid.cell_count()), geo::kHeatNoData));
    for (size_t j = 0; j < res.usable_index.size(); ++j)
      for (size_t k = 0; k < bands.size(); ++k)
        bands[k][size_t(res.usable_index[j])] = res.probabilities.at<float>(int(j), int(k));
    geo::HeatWriteOptions po;
    po.creation_options = o.creation_options;
    geo::write_band_stack_to(res.heat.grid, bands, res.model_classes, pending.back()->temp_path(), o.probabilities, po);
  }
  if (!o.report.empty()) {
    pending.push_back(std::make_unique<AtomicOutput>(o.report, o.overwrite));
    write_text(report_json(res, o, profile ? profile->name : o.table), pending.back()->temp_path(), o.report);
  }
  geo::HeatWriteOptions wo;
  wo.overwrite = o.overwrite;
  wo.creation_options = o.creation_options;
  geo::write_heat_raster(res.heat, o.output, wo);
  for (auto& p : pending) p->commit();
  report_progress(progress, 1.0, "done");
  return res;
}

}  // namespace heatcover::classify
