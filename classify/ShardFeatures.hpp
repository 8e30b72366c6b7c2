#pragma once
// Features of one shard (--srcwin / --projwin) that equal the one-shot run's: the neighbour
// context and the 3 x 3-cell window features of a cell look at its 8 neighbours, so the
// shard's features are computed on its window grown by one cell on every side (clipped to
// the full grid, as the one-shot run sees the grid's edge) and then cut back to the window.
#include "classify/Classify.hpp"
#include "geo/GridPlacement.hpp"
#include "geo/Raster.hpp"

namespace heatcover::classify {

// Cells around the window that features need: the context looks at the 8 neighbours (1
// cell); the window features at the 3 x 3 cells around a cell, through filters (Sobel,
// openings by a line of line_length_px pixels) whose response near a strip's end depends on
// pixels up to line_length_px further, so 1 + ceil(line_length_px / ppc) cells; 0 with
// neither. ppc: samples per cell side read.
int feature_halo_cells(const FeatureOptions& features, int ppc);

// The features of info.grid (a window of info.full_grid) grown by `ring` cells on every
// side (clipped to the full grid; into *ring_window, in full-grid cells, when given),
// computed on that window grown by feature_halo_cells(features, ppc) cells more; the same
// arguments as compute_cell_features. ring = 1 gives the cells the spatial step
// (--neighbour-weight) averages a shard's border cells with.
CellFeatures compute_window_features(const std::string& image, const geo::RasterInfo& info,
                                     const FeatureOptions& features, double min_valid_fraction,
                                     const std::string& cnn_model, int cnn_input_size,
                                     const ProgressFn& progress,
                                     const std::optional<double>& src_nodata, int threads = 1,
                                     int ring = 0, geo::GridWindow* ring_window = nullptr);

// The cells of window `to` out of features computed on window `from` (both in full-grid
// cells; to lies inside from).
CellFeatures cut_features(const CellFeatures& all, const geo::GridWindow& from, const geo::GridWindow& to);

}  // namespace heatcover::classify
