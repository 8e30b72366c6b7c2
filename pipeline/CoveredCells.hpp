#pragma once
// Cells searched before a plan (`plan --covered SOURCE`): read from a mission record, a
// routes.geojson (planned, assumed flown) or a flown track in any OGR format. The plan
// gives these cells reward 0 and flies over them as transits (plan::HeatGraph::set_precovered),
// or, with a detection model, counts their passes (CoverageReadOptions::passes).
//
// SOURCE forms (docs/missions-over-time.md, --covered):
//   RECORD.gpkg | RECORD.sqlite         every mission of a heatcover mission record
//   RECORD.gpkg:ID[,ID...]              chosen missions
//   ROUTES.geojson                      routes written by `plan` (their launch and cover waypoints)
//   TRACK.gpx | .kml | .csv | any OGR   a flown track: cells the camera swath overlaps
//   any of the first three + "@T"       only waypoints with eta_s <= T (e.g. @12min)
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geo/CellGrid.hpp"

class OGRGeometry;
class OGRLineString;

namespace heatcover::pipeline {

struct CoveredSource {
  std::string text;                    // as given
  std::string path;                    // the file
  std::vector<long long> mission_ids;  // RECORD:ID,ID (empty = every mission)
  double until_s = std::numeric_limits<double>::infinity();  // @T
};

// Splits SOURCE into file, mission ids and time; throws Error(Usage) on a bad suffix.
CoveredSource parse_covered_source(const std::string& text);

struct CoverageReadOptions {
  // Width of the camera's ground swath, centred on a flown track; 0 = the cell size.
  double footprint_m = 0;
  // When set (grid.rows x grid.cols): the passes over each cell are added to it, one per
  // launch or cover waypoint of a record or routes file, one per track (a detection model
  // takes earlier passes into account by POD, docs/detection.md).
  std::vector<uint16_t>* passes = nullptr;
};

struct CoveredFromSource {
  std::string source;   // as given
  std::string kind;     // "record", "routes" or "track"
  long cells = 0;       // cells of the grid this source marks
};

// Marks (sets to 1) in `covered` (grid.rows x grid.cols, row-major) every cell the source
// says was searched. A record or routes file from another grid (CRS, cell size or origin:
// a waypoint's lon/lat not in the cell its row/col names) is refused with Error(Data);
// an unreadable file with Error(Input), a track without coordinates with Error(Data).
CoveredFromSource mark_covered(const std::string& source_text, const geo::CellGrid& grid,
                               const CoverageReadOptions& options, std::vector<uint8_t>& covered);

// The track rule, exposed for tests: a cell counts as covered when the swath of width
// footprint_m centred on the line (grid CRS) overlaps its interior, i.e. when the distance
// from the line to the cell's square is less than footprint_m / 2.
void mark_cells_near_line(const OGRLineString& line_in_grid, const geo::CellGrid& grid, double footprint_m,
                          std::vector<uint8_t>& covered);

}  // namespace heatcover::pipeline
