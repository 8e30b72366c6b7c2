#pragma once
// --suggest N --suggest-out TODO.gpkg: the cells an analyst should label next. Candidates
// are the usable cells nobody labelled; unknown cells (features unlike any label) come
// first, then the least confident ones (lowest probability of the chosen class). To
// spread them over the scene, a candidate closer than a spacing to a cell already chosen
// is skipped; the spacing starts at half the side of a square of the scene's usable area
// shared among N cells and halves until N cells are chosen (or candidates run out).
// Ties go to the lower cell index, so the choice is deterministic.
//
// The layer holds one polygon per suggested cell in the CRS of the first --labels file
// (the grid CRS otherwise; GeoJSON in WGS84), with `class` empty for the analyst to fill,
// `predicted` and `confidence` (what the model thinks), `unknown` (boolean), `priority`
// (1 = most needed), `row` and `col`. Passed back as another --labels, the cells whose
// `class` was filled become labels; the others are ignored.
#include <string>
#include <vector>

#include "geo/CellGrid.hpp"

namespace heatcover::classify {

struct SuggestCandidates {
  std::vector<uint8_t> usable;      // rows*cols
  std::vector<uint8_t> labelled;    // rows*cols
  std::vector<uint8_t> unknown;     // rows*cols
  std::vector<float> confidence;    // rows*cols (-1 = no data)
};

// Cell indices in priority order, at most n.
std::vector<int> suggest_cells(const geo::CellGrid& grid, const SuggestCandidates& c, int n);

struct SuggestLayerOptions {
  std::string format;          // OGR driver; empty = from the extension
  std::string crs_from;        // a vector file whose layer CRS the polygons take (the labels)
};

// Writes the suggested cells to temp_path (an AtomicOutput's temporary file); path decides
// the format and names the target in errors. predicted[k] = class name of cell k's guess.
void write_suggestions_to(const geo::CellGrid& grid, const std::vector<int>& cells,
                          const std::vector<std::string>& predicted, const std::vector<float>& confidence,
                          const std::vector<uint8_t>& unknown, const std::string& temp_path,
                          const std::string& path, const SuggestLayerOptions& options);

}  // namespace heatcover::classify
