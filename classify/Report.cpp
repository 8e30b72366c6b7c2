#include "classify/Report.hpp"

#include <cpl_json.h>

#include "classify/Classify.hpp"

namespace heatcover::classify {

std::string report_json(const ClassifyResult& r, const ClassifyOptions& o, const std::string& profile_name) {
  CPLJSONDocument doc;
  CPLJSONObject root = doc.GetRoot();
  // An empty GeoJSON FeatureCollection with the report as foreign members (RFC 7946 6.1):
  // QGIS, GDAL and GeoJSON checkers open every .json of an output folder as GeoJSON, and
  // jq reads the members as before.
  root.Add("type", "FeatureCollection");
  root.Add("features", CPLJSONArray());
  root.Add("report_version", 1);
  root.Add("mode", !o.landcover.empty() ? "landcover" : (r.trained ? "train" : "model"));
  root.Add("image", !o.landcover.empty() ? o.landcover : o.image);
  if (!o.labels.empty()) root.Add("labels", o.labels);
  if (!o.model_in.empty()) root.Add("model", o.model_in);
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
    if (k < r.predicted_per_class.size()) c.Add("predicted_cells", r.predicted_per_class[k]);
    if (r.trained && k < r.cv.precision.size()) {
      c.Add("precision", r.cv.precision[k]);
      c.Add("recall", r.cv.recall[k]);
    }
    classes.Add(c);
  }
  root.Add("classes", classes);

  if (r.trained) {
    CPLJSONObject cv;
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
    CPLJSONObject confusion;
    CPLJSONArray names;
    for (const auto& n : r.model_classes) names.Add(n);
    confusion.Add("classes", names);
    confusion.Add("layout", "rows = labelled class, columns = predicted class");
    CPLJSONArray rows;
    for (const auto& row : r.cv.confusion) {
      CPLJSONArray a;
      for (int v : row) a.Add(v);
      rows.Add(a);
    }
    confusion.Add("matrix", rows);
    cv.Add("confusion_matrix", confusion);
    root.Add("cross_validation", cv);
  }
  CPLJSONObject t;
  t.Add("features_s", r.seconds_features);
  t.Add("training_s", r.seconds_training);
  t.Add("total_s", r.seconds_total);
  root.Add("timing", t);
  root.Add("summary", r.summary);
  return root.Format(CPLJSONObject::PrettyFormat::Pretty) + "\n";
}

}  // namespace heatcover::classify
