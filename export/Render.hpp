#pragma once
// The quick-look PNG: the heat raster in a colour scale with a legend, each UAV's route in
// its own colour (the same as in the KML) with its launch point marked, a scale bar, a
// north arrow and a title with the fleet totals. Drawn with OpenCV.
#include <opencv2/core.hpp>
#include <string>

#include "export/RoutesGeoJson.hpp"
#include "geo/HeatRaster.hpp"

namespace heatcover::out {

struct RenderOptions {
  bool overwrite = false;
  int map_size_px = 1000;   // the longer side of the map area (cells are whole pixels)
  std::string title;        // "" = "heatcover: <algorithm>, R = ..., sigma = ..."
};

// The picture as a BGR image. routes may be null (heat only). Throws Error(Data) when a
// route waypoint lies outside the raster's grid.
cv::Mat render_quicklook_image(const geo::HeatRaster& heat, const RoutesDocument* routes,
                               const RenderOptions& options);

// Reads heat_path (and routes if given), draws, writes png atomically ("-" = stdout).
void render_quicklook(const std::string& heat_path, const RoutesDocument* routes,
                      const std::string& png_path, const RenderOptions& options);

// Writes image as PNG to path (the temporary of an AtomicOutput); Error(Output) names target.
void write_png(const cv::Mat& image, const std::string& path, const std::string& target);

}  // namespace heatcover::out
