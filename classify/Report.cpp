#include "classify/Report.hpp"

#include <cpl_json.h>

#include "classify/Classify.hpp"
#include "core/Version.hpp"

namespace heatcover::classify {

namespace {

// A confusion matrix with its class names and layout.
CPLJSONObject confusion_json(const std::vector<std::string>& classes, const std::vector<std::vector<int>>& matrix) {
  CPLJSONObject confusion;
  CPLJSONArray names;
  for (const auto& n : classes) names.Add(n);
  confusion.Add("classes", names);
  confusion.Add("layout", "rows = labelled class, columns = predicted class");
  CPLJSONArray rows;
  for (const auto& row : matrix) {
    CPLJSONArray a;
    for (int v : row) a.Add(v);
    rows.Add(a);
  }
  confusion.Add("matrix", rows);
  return confusion;
}

}  // namespace

std::string report_json(const ClassifyResult& r, const ClassifyOptions& o, const std::string& profile_name) {
  CPLJSONDocument doc;
  CPLJSONObject root = doc.GetRoot();
  // An empty GeoJSON FeatureCollection with the report as foreign members (RFC 7946 6.1):
  // QGIS, GDAL and GeoJSON checkers open every .json of an output folder as GeoJSON, and
  // jq reads the members as before.
  root.Add("type", "FeatureCollection");
  root.Add("features", CPLJSONArray());
  root.Add("report_version", 2);
  root.Add("heatcover_version", version_string());
  // What matters first: the one-line summary, the warnings, the region-fold scores.
  root.Add("summary", r.summary);
  CPLJSONArray warnings;
  for (const auto& w : r.warnings) warnings.Add(w);
  root.Add("warnings", warnings);
  if (r.trained) {
    const std::string kind = o.svm.block_cells > 0 ? "spatial blocks of cells" : o.svm.region_folds ? "whole labelled regions" : "single cells";
    CPLJSONObject rf;
    rf.Add("folds_of", kind);
    rf.Add("folds", r.calibration.folds);
    rf.Add("accuracy", r.calibration.accuracy);
    rf.Add("balanced_accuracy", r.calibration.balanced_accuracy);
    rf.Add("chance_balanced_accuracy", r.model_classes.empty() ? 0.0 : 1.0 / double(r.model_classes.size()));
    rf.Add("about", "the calibrated classifier (argmax of the class probabilities) scored on cells whose fold "
                    "never trained it; with region folds a region is never on both sides of a split");
    rf.Add("confusion_matrix", confusion_json(r.model_classes, r.calibration.confusion));
    root.Add("region_folds", rf);
    CPLJSONObject cal;
    cal.Add("method", "one RBF SVM per pair of classes, Platt sigmoids fitted on out-of-fold decision values, pairwise coupling (Wu, Lin & Weng 2004), "
                      "then an isotonic map of the top probability fitted on the cross-fitted out-of-fold probabilities (blocks of at least a sixth of the cells); "
                      "scored by nested cross-fitting on the folds above (a fold's cells are mapped by sigmoids and a map fitted without them)");
    cal.Add("ece", r.calibration.ece);
    cal.Add("mean_bin_gap", r.calibration.mean_bin_gap);
    cal.Add("mean_bin_gap_equal_mass", r.calibration.mean_bin_gap_equal_mass);
    cal.Add("brier", r.calibration.brier);
    auto bins_json = [](const std::vector<ReliabilityBin>& bins) {
      CPLJSONArray out;
      for (const auto& b : bins) {
        CPLJSONObject jb;
        jb.Add("confidence_from", b.lo);
        jb.Add("confidence_to", b.hi);
        jb.Add("cells", b.cells);
        jb.Add("mean_confidence", b.mean_confidence);
        jb.Add("accuracy", b.accuracy);
        out.Add(jb);
      }
      return out;
    };
    cal.Add("reliability", bins_json(r.calibration.bins));
    cal.Add("reliability_equal_mass", bins_json(r.calibration.mass_bins));
    CPLJSONObject before;
    before.Add("ece", r.calibration.before_map.ece);
    before.Add("mean_bin_gap", r.calibration.before_map.mean_bin_gap);
    before.Add("mean_bin_gap_equal_mass", r.calibration.before_map.mean_bin_gap_equal_mass);
    before.Add("brier", r.calibration.before_map.brier);
    before.Add("reliability", bins_json(r.calibration.before_map.bins));
    cal.Add("before_map", before);
    root.Add("calibration", cal);
  }
  if (o.landcover.empty() && o.flag_unknown) {
    CPLJSONObject u;
    u.Add("cells", r.unknown_cells);
    u.Add("heat", o.unknown_heat);
    u.Add("test", "mean distance to the 5 nearest labelled cells (standardised features, each scaled by the square "
                  "root of its relative Fisher score on the labels) above the 99th percentile of the labelled cells' "
                  "distance to the labelled cells outside their own fold");
    u.Add("distance_threshold", r.novelty_threshold);
    if (r.unknown_cells > 0) {
      CPLJSONObject box;
      box.Add("row_min", r.unknown_row_min);
      box.Add("row_max", r.unknown_row_max);
      box.Add("col_min", r.unknown_col_min);
      box.Add("col_max", r.unknown_col_max);
      const geo::CellGrid& g = r.heat.grid;
      CPLJSONArray bbox;  // grid CRS: min x, min y, max x, max y
      bbox.Add(g.origin_x + r.unknown_col_min * g.cell_size_m);
      bbox.Add(g.origin_y - (r.unknown_row_max + 1) * g.cell_size_m);
      bbox.Add(g.origin_x + (r.unknown_col_max + 1) * g.cell_size_m);
      bbox.Add(g.origin_y - r.unknown_row_min * g.cell_size_m);
      box.Add("bbox_grid_crs", bbox);
      u.Add("where", box);
    }
    root.Add("unknown", u);
  }
  root.Add("mode", !o.landcover.empty() ? "landcover" : (r.trained ? "train" : "model"));
  root.Add("image", !o.landcover.empty() ? o.landcover : o.image);
  if (!o.labels.empty()) root.Add("labels", o.labels);
  if (!o.model_in.empty()) root.Add("model", o.model_in);
  if (!o.before.empty()) root.Add("before", o.before);
  if (r.footprints.used) {
    const FootprintCounts& f = r.footprints;
    CPLJSONObject fp;
    fp.Add("min_share", o.label_options.footprints.min_share);
    if (!o.label_options.footprints.open_class.empty()) fp.Add("open_class", o.label_options.footprints.open_class);
    fp.Add("buildings", f.buildings);
    fp.Add("buildings_without_class", f.buildings_without_class);
    fp.Add("building_cells", f.building_cells);
    fp.Add("open_cells", f.open_cells);
    fp.Add("cells_without_building_unlabelled", f.empty_cells);
    fp.Add("dropped_under_min_share", f.dropped_small_share);
    fp.Add("dropped_unclassified_buildings_only", f.dropped_unclassified);
    fp.Add("outside_extent", f.outside_extent);
    root.Add("footprints", fp);
  }
  root.Add("profile", profile_name);
  CPLJSONObject grid;
  grid.Add("rows", r.heat.grid.rows);
  grid.Add("cols", r.heat.grid.cols);
  grid.Add("cell_size_m", r.heat.grid.cell_size_m);
  grid.Add("cells", static_cast<GInt64>(r.heat.grid.cell_count()));
  grid.Add("usable_cells", r.usable_cells);
  grid.Add("labelled_cells", r.labelled_cells);
  root.Add("grid", grid);
  root.Add("feature_count", r.feature_count);

  CPLJSONArray classes;
  for (size_t k = 0; k < r.model_classes.size(); ++k) {
    CPLJSONObject c;
    c.Add("class", r.model_classes[k]);
    if (k < r.labelled_per_class.size()) c.Add("labelled_cells", r.labelled_per_class[k]);
    if (k < r.regions_per_class.size()) c.Add("labelled_regions", r.regions_per_class[k]);
    if (k < r.predicted_per_class.size()) c.Add("predicted_cells", r.predicted_per_class[k]);
    if (r.trained && k < r.calibration.precision.size()) {
      // From the region folds (README: cell folds overstate them).
      c.Add("precision", r.calibration.precision[k]);
      c.Add("recall", r.calibration.recall[k]);
    }
    classes.Add(c);
  }
  root.Add("classes", classes);

  if (r.trained) {
    CPLJSONObject cv;
    cv.Add("about", "the (C, gamma) search with the multi-class SVM; accuracy and confusion_matrix are the "
                    "stratified cell-wise k-fold of the chosen pair (optimistic: neighbouring cells share features)");
    cv.Add("folds", r.cv.folds);
    cv.Add("fold_block_cells", o.svm.block_cells);
    cv.Add("fold_by_labelled_region", o.svm.region_folds && o.svm.block_cells <= 0);
    if (r.cv.grouped) {
      cv.Add("selection_accuracy", r.cv.selection_accuracy);
      cv.Add("selection_balanced_accuracy", r.cv.selection_balanced_accuracy);
    }
    cv.Add("accuracy", r.cv.accuracy);
    cv.Add("balanced_accuracy", r.cv.balanced_accuracy);
    cv.Add("C", r.cv.c);
    cv.Add("gamma", r.cv.gamma);
    cv.Add("candidates", r.cv.candidates);
    cv.Add("selection", o.svm.region_folds && o.svm.block_cells <= 0 ? "grid search over C and gamma scored by k-fold over whole labelled regions (connected cells of one class; selection_accuracy); accuracy and the confusion matrix are the stratified cell-wise k-fold of the chosen pair"
                        : o.svm.block_cells > 0
                                 ? "grid search over C and gamma scored by k-fold over spatial blocks of cells (selection_accuracy); accuracy and the confusion matrix are the stratified cell-wise k-fold of the chosen pair"
                                 : "stratified k-fold over single cells, grid search over C and gamma; the accuracy is that of the chosen pair "
                                   "(optimistic: neighbouring labelled cells share context features; --cv-block 4 gives a spatial estimate)");
    cv.Add("confusion_matrix", confusion_json(r.model_classes, r.cv.confusion));
    root.Add("cross_validation", cv);
    CPLJSONObject forest;
    forest.Add("about", "random forest whose vote shares are averaged with the calibrated SVMs' probabilities "
                        "before the recalibration map (weight 0: the SVMs alone)");
    forest.Add("weight", o.forest.weight);
    forest.Add("trees", o.forest.trees);
    forest.Add("max_depth", o.forest.max_depth);
    forest.Add("min_samples", o.forest.min_samples);
    root.Add("forest", forest);
    CPLJSONObject spatial;
    spatial.Add("about", "each cell's class probabilities averaged with its usable 8-neighbours' by this weight "
                         "before the recalibration map, in the calibration too (0: none)");
    spatial.Add("neighbour_weight", o.neighbour_weight);
    root.Add("spatial_step", spatial);
    CPLJSONObject pw;
    pw.Add("about", "each pair's SVM on the standardised features scaled by sqrt(F / mean F), F a feature's Fisher "
                    "score on that pair's two classes, computed on the SVM's own training cells (false: unscaled)");
    pw.Add("enabled", o.svm.pair_weights);
    root.Add("pair_weights", pw);
  }
  CPLJSONObject t;
  t.Add("features_s", r.seconds_features);
  t.Add("training_s", r.seconds_training);
  t.Add("total_s", r.seconds_total);
  root.Add("timing", t);
  return root.Format(CPLJSONObject::PrettyFormat::Pretty) + "\n";
}

}  // namespace heatcover::classify
