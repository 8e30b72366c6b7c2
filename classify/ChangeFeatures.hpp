#pragma once
// Change features against a pre-event image (classify --before PRE.tif): per cell, how the
// post-event pixels differ from the pre-event ones, made robust to a shift of a few pixels
// (another sensor, date and look angle: roofs lean by a metre or two off nadir):
//   match     best normalised cross-correlation of the post cell (less a margin of 5 % of the
//             cell side, 2 m at 40 m cells) with the pre cell at every shift within that
//             margin, on lightness and on gradient magnitude; the same for each of the 4 x 4
//             blocks of the cell (mean, minimum, share under 0.5: part of a block collapsed);
//             the mean absolute difference of the standardised lightness at the best shift
//   stats     differences of shift-invariant statistics: gradient mean and edge density
//             (texture loss or rubble), chi-square distances of the LBP(8,1) and standardised
//             lightness histograms, lightness mean and spread, chromaticity (roof colour)
//   tarp      share of blue-tarp pixels (blue well above red and green) after, and its rise
// Normalised correlations and standardised histograms ignore a gain and offset between the
// two sensors. Both images are read on the same cell grid with the same samples per cell.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "classify/Features.hpp"
#include "geo/Raster.hpp"

namespace heatcover::classify {

int change_feature_count();
std::vector<std::string> change_feature_names();

// post and pre: the same row of cells of the two images (same cols and ppc). Returns
// post.cols x change_feature_count() CV_32F; pre_valid gets the share of valid pre pixels.
cv::Mat change_row_features(const geo::CellRowPixels& post, const geo::CellRowPixels& pre,
                            const BandLayout& layout, std::vector<float>& pre_valid);

// Throws Error(Data) naming BEFORE when it has another band count, another pixel size (by
// more than 5 %) or does not overlap the image; Error(Crs) when its CRS is another.
void check_before_image(const geo::RasterInfo& image, const std::string& before);

// The feature options for the image: for a new model (model_path empty) the VHR features
// at 1 m pixels or finer (and kVhrPixelsPerCell samples per cell unless set) and the change
// features with a BEFORE image; a loaded model's own, refusing a missing or unneeded
// --before (Error(Usage)). Checks BEFORE (check_before_image) and sets fo.before.
FeatureOptions prepare_image_features(FeatureOptions fo, const geo::RasterInfo& image, const std::string& before,
                                      const std::string& model_path);

}  // namespace heatcover::classify
