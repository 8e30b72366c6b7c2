#include "classify/ShardFeatures.hpp"

#include <algorithm>

#include "geo/GridPlacement.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::classify {

int feature_halo_cells(const FeatureOptions& f, int ppc) {
  if (f.window) {
    const int len = std::max(3, f.line_length_px | 1);
    return 1 + (len + std::max(1, ppc) - 1) / std::max(1, ppc);
  }
  return f.context ? 1 : 0;
}

CellFeatures compute_window_features(const std::string& image, const geo::RasterInfo& info,
                                     const FeatureOptions& fo, double min_valid_fraction,
                                     const std::string& cnn_model, int cnn_input_size,
                                     const ProgressFn& progress,
                                     const std::optional<double>& src_nodata, int threads) {
  const DefaultStage stage("classify");
  const geo::GridWindow& w = info.window;
  int ppc = std::max(1, info.pixels_per_cell);
  if (fo.max_pixels_per_cell > 0) ppc = std::min(ppc, fo.max_pixels_per_cell);
  const geo::GridWindow grown = geo::grow_window(info.full_grid, w, feature_halo_cells(fo, ppc));
  const bool same = grown.col_off == w.col_off && grown.row_off == w.row_off && grown.cols == w.cols &&
                    grown.rows == w.rows;
  if (same)
    return compute_cell_features(image, info.grid, fo, min_valid_fraction, cnn_model, cnn_input_size,
                                 progress, src_nodata, threads);
  const geo::CellGrid read_grid = geo::sub_grid(info.full_grid, grown);
  CellFeatures all = compute_cell_features(image, read_grid, fo, min_valid_fraction, cnn_model, cnn_input_size,
                                           progress, src_nodata, threads);
  CellFeatures out;
  out.layout = all.layout;
  out.cnn_dims = all.cnn_dims;
  const int n = w.rows * w.cols;
  out.features.create(n, all.features.cols, CV_32F);
  out.valid_fraction.assign(size_t(n), 0.0f);
  out.usable.assign(size_t(n), 0);
  const int dr = w.row_off - grown.row_off, dc = w.col_off - grown.col_off;
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.cols; ++c) {
      const int from = (r + dr) * grown.cols + (c + dc), to = r * w.cols + c;
      all.features.row(from).copyTo(out.features.row(to));
      out.valid_fraction[size_t(to)] = all.valid_fraction[size_t(from)];
      out.usable[size_t(to)] = all.usable[size_t(from)];
    }
  return out;
}

}  // namespace heatcover::classify
