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

CellFeatures cut_features(const CellFeatures& all, const geo::GridWindow& from, const geo::GridWindow& to) {
  CellFeatures out;
  out.layout = all.layout;
  out.cnn_dims = all.cnn_dims;
  const int n = to.rows * to.cols;
  out.features.create(n, all.features.cols, CV_32F);
  out.valid_fraction.assign(size_t(n), 0.0f);
  out.usable.assign(size_t(n), 0);
  const int dr = to.row_off - from.row_off, dc = to.col_off - from.col_off;
  for (int r = 0; r < to.rows; ++r)
    for (int c = 0; c < to.cols; ++c) {
      const int src = (r + dr) * from.cols + (c + dc), dst = r * to.cols + c;
      all.features.row(src).copyTo(out.features.row(dst));
      out.valid_fraction[size_t(dst)] = all.valid_fraction[size_t(src)];
      out.usable[size_t(dst)] = all.usable[size_t(src)];
    }
  return out;
}

CellFeatures compute_window_features(const std::string& image, const geo::RasterInfo& info,
                                     const FeatureOptions& fo, double min_valid_fraction,
                                     const std::string& cnn_model, int cnn_input_size,
                                     const ProgressFn& progress,
                                     const std::optional<double>& src_nodata, int threads, int ring,
                                     geo::GridWindow* ring_window) {
  const DefaultStage stage("classify");
  int ppc = std::max(1, info.pixels_per_cell);
  if (fo.max_pixels_per_cell > 0) ppc = std::min(ppc, fo.max_pixels_per_cell);
  const geo::GridWindow target = geo::grow_window(info.full_grid, info.window, std::max(0, ring));
  if (ring_window) *ring_window = target;
  const geo::GridWindow grown = geo::grow_window(info.full_grid, target, feature_halo_cells(fo, ppc));
  auto same = [](const geo::GridWindow& a, const geo::GridWindow& b) {
    return a.col_off == b.col_off && a.row_off == b.row_off && a.cols == b.cols && a.rows == b.rows;
  };
  if (same(grown, info.window))
    return compute_cell_features(image, info.grid, fo, min_valid_fraction, cnn_model, cnn_input_size,
                                 progress, src_nodata, threads);
  const CellFeatures all = compute_cell_features(image, geo::sub_grid(info.full_grid, grown), fo, min_valid_fraction,
                                                 cnn_model, cnn_input_size, progress, src_nodata, threads);
  return cut_features(all, grown, target);
}

}  // namespace heatcover::classify
