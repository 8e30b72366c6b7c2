#pragma once
// The heat raster: one pixel per cell on the cell grid. Band 1 Float32 heat in [0, 1]
// with no-data -1; band 2 class index (integral values, Float32 because a GeoTIFF has one
// data type per file; no-data -1 like band 1 because a GeoTIFF has one no-data value per
// file) whose category names are the class names, also stored inside the file as band
// metadata CLASS_<index>=<name> (category names alone need a .aux.xml side file)
// (optional). In memory, class_index holds kClassNoData (255) for cells without a class. This is what classify writes and plan reads; an analyst may make one by
// hand in QGIS (any single-band raster with values in [0, 1]).
#include <cstdint>
#include <string>
#include <vector>

#include "geo/CellGrid.hpp"

namespace heatcover::geo {

constexpr float kHeatNoData = -1.0f;
constexpr uint8_t kClassNoData = 255;

struct HeatRaster {
  CellGrid grid;
  std::vector<float> heat;             // rows*cols, row-major; kHeatNoData where no data
  std::vector<uint8_t> class_index;    // rows*cols or empty; kClassNoData where no data
  std::vector<std::string> class_names;  // index -> name (band 2 category names)
  // Band 3 `confidence` (optional; written only with band 2): the calibrated probability
  // of the cell's class in [0, 1] (1 for labelled cells), -1 where no data.
  std::vector<float> confidence;
  // Band 4 `novelty` (optional; written only with band 3): the distance of the cell's
  // features to the nearest labelled cells over the unknown threshold (> 1 = unknown).
  std::vector<float> novelty;
};

// Band layout of the heat GeoTIFF (band descriptions as gdalinfo and QGIS show them).
constexpr int kHeatBand = 1, kClassBand = 2, kConfidenceBand = 3, kNoveltyBand = 4;

// No options yet; errors name the stage open on this thread ("plan" when none is).
struct HeatReadOptions {};

// Reads a heat raster ("-" = stdin). Validates: north-up square pixels in a projected
// metric CRS, heat in [0,1] or no-data; throws Error(Input/Data/Crs) naming the file.
HeatRaster read_heat_raster(const std::string& path, const HeatReadOptions& options = {});

struct HeatWriteOptions {
  bool overwrite = false;
  std::vector<std::string> creation_options;  // -co NAME=VALUE, passed to GTiff
};

// Writes a GeoTIFF atomically ("-" = stdout, as a streamable GeoTIFF).
void write_heat_raster(const HeatRaster& heat, const std::string& path,
                       const HeatWriteOptions& options);

// Writes Float32 bands on the grid (no-data -1), band i described as names[i]; to
// temp_path (an AtomicOutput's temporary file), path names the target in errors.
void write_band_stack_to(const CellGrid& grid, const std::vector<std::vector<float>>& bands,
                         const std::vector<std::string>& names, const std::string& temp_path,
                         const std::string& path, const HeatWriteOptions& options);

}  // namespace heatcover::geo
