#pragma once
// QGIS default styles for the files the tile and classify stages write (export/QgisStyles.hpp
// has the styles): the cell grid's, the classes' and the suggestions' GeoPackages get
// `layer_styles`, a heat raster gets heat.qml (band 1) and heat.class.qml (band 2) beside it.
#include <string>

#include "classify/Classify.hpp"

namespace heatcover::pipeline {

// After tile: styles a GeoPackage cell grid (other drivers and stdout: nothing).
void style_cell_grid(const std::string& path, const std::string& driver);

// After classify: heat.qml/heat.class.qml beside the heat raster (not for stdout) and the
// styles of a GeoPackage --classes-out.
void style_classify_outputs(const classify::ClassifyOptions& options, const classify::ClassifyResult& result);

}  // namespace heatcover::pipeline
