#pragma once
// --suggest N --suggest-out TODO.gpkg: the cells an analyst should label next. Candidates
// are the usable cells nobody labelled; unknown cells (features unlike any label) come
// first, then the least confident ones (lowest probability of the chosen class). To
// spread them over the scene, a candidate closer than a spacing to a cell already chosen
// is skipped; the spacing starts at half the side of a square of the scene's usable area
// shared among N cells and halves until N cells are chosen (or candidates run out).
// Ties go to the lower cell index, so the choice is deterministic.
//
// A class labelled in one region only has no second place to test it on (classify warns
// of it): with second_place set, up to second_place_count cells come before all others,
// the likeliest to be such a class away from its region (highest score), spread the same
// way. Whatever the analyst finds there (the class, or what looks like it) teaches the model
// where that class is and is not.
//
// The layer holds one polygon per suggested cell in the CRS of the first --labels file
// (the grid CRS otherwise; GeoJSON in WGS84), with `class` empty for the analyst to fill,
// `predicted` and `confidence` (what the model thinks), `unknown` (boolean), `priority`
// (1 = most needed), `reason` (why it was chosen), `row` and `col`. Passed back as another
// --labels, the cells whose `class` was filled become labels; the others are ignored.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "geo/CellGrid.hpp"

namespace heatcover::classify {

inline constexpr const char* kSuggestionsLayerName = "suggestions";

struct SuggestCandidates {
  std::vector<uint8_t> usable;      // rows*cols
  std::vector<uint8_t> labelled;    // rows*cols
  std::vector<uint8_t> unknown;     // rows*cols
  std::vector<float> confidence;    // rows*cols (-1 = no data)
  // rows*cols: the probability of the likeliest class labelled in one region only, 0 where
  // no such class is sought (labelled cells, cells beside its region); empty = none.
  std::vector<float> second_place;
  int second_place_count = 0;
};

// The second_place scores: for each class labelled in one region only
// (regions_per_class[c] == 1), the probability of that class on every unlabelled usable cell
// two cells or more from its labels (label_of_cell: model class per cell, -1 = unlabelled;
// probabilities: one row per usable_index entry, one column per model class). Per cell the
// likeliest such class (class_of, -1 = none) and its probability; classes = how many are sought.
struct SecondPlace {
  std::vector<float> score;
  std::vector<int> class_of;
  int classes = 0;
};
SecondPlace second_place_scores(const geo::CellGrid& grid, const std::vector<int>& label_of_cell,
                                const cv::Mat& probabilities, const std::vector<int>& usable_index,
                                const std::vector<int>& regions_per_class);

// Cell indices in priority order, at most n; *second_place_chosen (optional) receives how
// many of the first ones were chosen for second_place.
std::vector<int> suggest_cells(const geo::CellGrid& grid, const SuggestCandidates& c, int n,
                               int* second_place_chosen = nullptr);

// Why each of cells (suggest_cells' result, whose first second_place_chosen were chosen
// for second_place) was chosen: "likeliest 'water' away from its one labelled region
// (p = 0.04)", "unknown terrain" or "least confident" (the layer's `reason`).
std::vector<std::string> suggestion_reasons(const std::vector<int>& cells, int second_place_chosen,
                                            const SuggestCandidates& c, const SecondPlace& second,
                                            const std::vector<std::string>& class_names);

struct SuggestLayerOptions {
  std::string format;          // OGR driver; empty = from the extension
  std::string crs_from;        // a vector file whose layer CRS the polygons take (the labels)
};

// Writes the suggested cells to temp_path (an AtomicOutput's temporary file); path decides
// the format and names the target in errors. predicted[k] = class name of cell k's guess,
// reason[k] = why it was chosen (the layer's `reason`).
void write_suggestions_to(const geo::CellGrid& grid, const std::vector<int>& cells,
                          const std::vector<std::string>& predicted, const std::vector<float>& confidence,
                          const std::vector<uint8_t>& unknown, const std::vector<std::string>& reason,
                          const std::string& temp_path, const std::string& path,
                          const SuggestLayerOptions& options);

}  // namespace heatcover::classify
