#pragma once
// Cell labels from graded building footprints (a damage assessment: xBD, Copernicus EMS, a
// field survey layer). Per cell, the buildings of the layer are intersected with the cell
// (OGR/GEOS areas):
//   building cell  the classified buildings cover at least min_share of the cell: the cell
//                  takes the area-weighted grade of the buildings in it (grade = the heat of
//                  their class in the profile): of the classes present in the cell, the one
//                  whose heat is nearest to the area-weighted mean heat (the higher on a tie)
//   dropped        buildings cover less than min_share of the cell, or only buildings whose
//                  class is unknown (class-map '-', empty field): neither building nor open
//   open cell      no building at all and the cell's centre lies inside the layer's extent
//                  (the bounding box of its footprints, in the grid CRS): the class
//                  open_class, only when it is given (else unlabelled)
// Cells outside the layer's extent stay unlabelled. A labelled region (CellLabels::cell_area,
// the unit of classify's region folds) is the cells of one class in one block of 3 x 3 cells:
// the open land or the collapsed blocks of a scene are one connected run of cells, and a
// fold holding all of one class out would train without it.
#include <string>

#include "classify/HeatProfile.hpp"
#include "geo/CellGrid.hpp"

namespace heatcover::classify {

struct CellLabels;
struct LabelOptions;

struct FootprintOptions {
  bool enabled = false;     // --footprints (implied by the two options below)
  double min_share = 0.1;   // --footprint-min-share: share of a cell the buildings must cover
  std::string open_class;   // --open-class: class of cells with no building in the extent
};

// What each rule kept and dropped (stderr and report.json "footprints").
struct FootprintCounts {
  bool used = false;
  int buildings = 0;              // footprints with a class of the profile
  int buildings_without_class = 0;
  int building_cells = 0;         // labelled by the area-weighted grade
  int open_cells = 0;             // labelled open_class
  int empty_cells = 0;            // no building, inside the extent, left unlabelled (no open_class)
  int dropped_small_share = 0;    // 0 < building share < min_share
  int dropped_unclassified = 0;   // only buildings without a class
  int outside_extent = 0;         // no building, outside the layer's extent
  std::string summary() const;    // one line for stderr
};

// Reads the footprints and labels the cells of grid by the rule above. The errors of
// read_labels (unreadable file, missing class field, unknown class, CRS) and Error(Data) when
// open_class is not in the profile or no footprint falls inside the grid.
CellLabels footprint_labels(const std::string& path, const geo::CellGrid& grid, const HeatProfile& profile,
                            const LabelOptions& options);

}  // namespace heatcover::classify
