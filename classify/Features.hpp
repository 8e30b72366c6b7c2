#pragma once
// Handcrafted per-cell features computed with OpenCV from the pixels of each 40 m cell:
// colour, texture, NDVI/NDWI (or colour invariants without NIR), the orientation
// histogram's shape, neighbour context and window (shape) features; at 0.3-1 m pixels texture
// and shape features (VhrFeatures.hpp); with a pre-event image, change features
// (ChangeFeatures.hpp).
// The one idea: the same functions serve training and prediction, so a model always sees
// features computed exactly the way it was trained. The list in full: docs/classifier.md.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "geo/Raster.hpp"

namespace heatcover::classify {

struct FeatureOptions {
  int hue_bins = 8;         // hue histogram bins (saturation-weighted)
  int orientation_bins = 8; // gradient orientation bins over [0, 180) degrees
  bool context = true;      // append the neighbour-mean of the base features
  // Colour invariants among the base features of an RGB image without a NIR band: rg
  // chromaticity and normalised green-red and blue-red differences, which scaling the
  // brightness of all bands alike (shade, sun angle, exposure) does not move. With a NIR
  // band, NDVI and NDWI are such normalised differences already (and these measured worse
  // on the Haiti sample, BENCHMARKS.md), so they are not added there.
  bool invariants = true;
  // The orientation histogram's shape (peak, beside-peak and perpendicular shares) among
  // the base features: one direction of gradients whatever that direction is. The
  // histogram itself tells a north-south road from an east-west one, which no label of
  // one road teaches about another (BENCHMARKS.md).
  bool orientation_shape = true;
  bool window = true;       // append the window (multi-scale shape) features
  int line_length_px = 7;   // line structuring element length for the road response
  // Samples per cell side the features are computed from (finer imagery is averaged down
  // while reading); 0 = the image's own resolution. Stored in the model file.
  int max_pixels_per_cell = 32;
  // The VHR texture and shape features (classify/VhrFeatures.hpp) among the base features:
  // set for a new model when the image's pixels are 1 m or finer; stored in the model file.
  bool vhr = false;
  // The change features against a pre-event image (classify/ChangeFeatures.hpp), after the
  // window features; stored in the model file (which then needs --before).
  bool change = false;
  std::string before;       // the pre-event image of the change features (not stored)
};

// What the pixels are: how many colour bands, which is which, and the value scale.
struct BandLayout {
  int bands = 0;
  geo::BandRoles roles;
  double scale = 1.0 / 255.0;  // multiplies raw values into [0, 1]
  bool has_nir() const { return roles.nir >= 0; }
  bool has_colour() const { return roles.red >= 0 && roles.green >= 0 && roles.blue >= 0; }
  // Whether the colour invariants (FeatureOptions::invariants) are among the base features.
  bool colour_invariants(bool enabled) const { return enabled && has_colour() && !has_nir(); }
};

// Number and names of the base features (before context) for a band layout.
int base_feature_count(const BandLayout& layout, const FeatureOptions& options);
std::vector<std::string> base_feature_names(const BandLayout& layout, const FeatureOptions& options);

// Base features of one row of cells: a px.cols x base_feature_count() CV_32F matrix.
// valid_fraction (optional) receives the share of valid pixels of each cell.
cv::Mat row_features(const geo::CellRowPixels& px, const BandLayout& layout,
                     const FeatureOptions& options, std::vector<float>* valid_fraction = nullptr);

// The 8-bit RGB image of each cell of a row (ppc x ppc, CV_8UC3 in R,G,B order), for
// deep feature extractors. Grey images are replicated into the three channels.
std::vector<cv::Mat> row_cell_images(const geo::CellRowPixels& px, const BandLayout& layout);

// Window features of the cells of row `cur`; prev/next are the rows above and below
// (nullptr at the image edge). Returns cur.cols x window_feature_count() CV_32F.
int window_feature_count(const BandLayout& layout);
std::vector<std::string> window_feature_names(const BandLayout& layout);
cv::Mat window_features(const geo::CellRowPixels* prev, const geo::CellRowPixels& cur,
                        const geo::CellRowPixels* next, const BandLayout& layout,
                        const FeatureOptions& options);

// Appends neighbour context: for a rows*cols x D matrix of base features (row-major cell
// order) returns rows*cols x 2D, the second half being the mean of the usable 8-neighbours
// (the cell's own features when it has none). usable[i] == 0 marks cells without data.
cv::Mat add_context(const cv::Mat& base, int rows, int cols, const std::vector<uint8_t>& usable);

// The usable 8-neighbours of cell i of a rows x cols grid (row-major cell indices, in row
// then column order): the cells add_context averages, and the spatial step of classify.
std::vector<int> usable_neighbours(int i, int rows, int cols, const std::vector<uint8_t>& usable);

}  // namespace heatcover::classify
