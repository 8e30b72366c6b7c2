#include "pipeline/QgisOutputs.hpp"

#include "classify/ClassesLayer.hpp"
#include "classify/Suggest.hpp"
#include "core/ErrorContext.hpp"
#include "export/QgisStyles.hpp"

namespace heatcover::pipeline {

void style_cell_grid(const std::string& path, const std::string& driver) {
  if (path == "-" || driver != "GPKG") return;
  out::add_layer_styles(path, out::grid_styles());
}

void style_classify_outputs(const classify::ClassifyOptions& o, const classify::ClassifyResult& r) {
  const ScopedStage stage("classify");
  out::write_heat_styles(o.output, r.heat.class_names, o.overwrite);
  if (!o.classes_out.empty() && o.classes_out != "-" &&
      classify::classes_driver_for(o.classes_out, o.classes_format) == "GPKG")
    out::add_layer_styles(o.classes_out, out::classes_styles(r.heat.class_names, classify::kClassesLayerName));
  if (!o.suggest_out.empty() && classify::classes_driver_for(o.suggest_out, "") == "GPKG")
    out::add_layer_styles(o.suggest_out, out::suggestions_styles(classify::kSuggestionsLayerName));
}

}  // namespace heatcover::pipeline
