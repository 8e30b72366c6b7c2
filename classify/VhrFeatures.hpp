#pragma once
// Texture and shape features for 0.3-1 m imagery (FeatureOptions::vhr), where a 40 m cell
// holds 40-130 pixels a side and a roof, a pile of rubble, a lawn, a crown and a road are
// each many pixels wide. Computed on the lightness of a row strip (RGB or one grey band):
//   lbp2      uniform LBP(8,2) histogram (the base features hold LBP(8,1))
//   edges     share of pixels whose gradient exceeds 0.05, 0.1 and 0.2 (edge density)
//   coherence structure-tensor coherence: pixel mean, energy-weighted mean, whole cell
//   mbi       morphological building index (Huang & Zhang 2011): white top-hats by linear
//             openings of 5, 10, 20, 40 and 60 % of the cell side (2-24 m at 40 m cells) in
//             4 directions, averaged; its mean, standard deviation and shares above 0.05
//             and 0.1; the dark top-hat mean (shadows); from 32 samples per cell side on
//             a half-resolution copy (the lines halve with it)
//   rough     mean absolute Laplacian, share of dark (< 0.15) pixels
// Lengths scale with the samples per cell, so the features mean the same ground sizes at
// any pixel size. Each row strip is filtered on its own (no neighbour rows).
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "geo/Raster.hpp"

namespace heatcover::classify {

// Whether a new model on pixels of this size (ground metres) gets the VHR features.
inline bool is_vhr_pixel(double pixel_size_m) { return pixel_size_m > 0 && pixel_size_m <= 1.0; }

// Samples per cell side read for the features of a VHR model when --max-pixels-per-cell is
// left at its default (every pixel of a 40 m cell at 0.42 m or coarser).
constexpr int kVhrPixelsPerCell = 96;

// The gain on the values (after the band layout's scale to [0, 1]) of a dark VHR image: a
// 16-bit panchromatic band scaled by its maximum has a mean of a few hundredths, where the
// lightness thresholds of the features see nothing. 0.4 / mean when the mean (of a 256 x
// 256 decimated read of the grey or red band) is under 0.2, else 1. Per image, so a
// model applied to another image sees that image's values brought to the same level.
double vhr_value_gain(const std::string& image, int band, double scale);

int vhr_feature_count();
std::vector<std::string> vhr_feature_names();

// lightness: ppc x cols*ppc CV_32F in [0, 1] of the row px. Returns px.cols x
// vhr_feature_count() CV_32F (valid pixels only; zeros for a cell without any).
cv::Mat vhr_row_features(const cv::Mat& lightness, const geo::CellRowPixels& px);

}  // namespace heatcover::classify
