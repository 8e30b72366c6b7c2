#pragma once
// The mission record: an SQLite database that is also a GeoPackage, one `mission` row per
// planned mission with its inputs, UAVs, waypoints and cells.
// The one idea: each mission is appended in one SQLite transaction, so a crash leaves the
// record as it was. The schema (PRAGMA user_version is the GeoPackage version; the record's
// own is heatcover_meta.schema_version) and how code fills a MissionRecord (describe_input,
// cells_from_heat, append_mission): docs/mission-record.md.
#include <string>
#include <utility>
#include <vector>

#include "export/Cells.hpp"
#include "export/RoutesGeoJson.hpp"

namespace heatcover::out {

// 2: a `sortie` column on the uav and waypoint tables (--sorties); a schema 1 record gets it
// (with 1 in its existing rows) when a mission is appended.
constexpr int kMissionRecordSchemaVersion = 2;

struct RecordedInput {
  std::string role;         // "image", "labels", "model", "heat", "routes", "landcover", "dem"...
  std::string path;         // as given on the command line ("-" for stdin)
  long long size_bytes = -1;  // -1 when unknown (stdin)
  std::string sha256;       // lowercase hex; "" when unknown
};

// Size and SHA-256 of a file ("-" gives size -1 and an empty digest: hash the bytes
// yourself with sha256_bytes and fill them in). Throws Error(Input) naming the file.
RecordedInput describe_input(const std::string& path, const std::string& role);

struct MissionRecord {
  std::string created_utc;         // ISO 8601 "2026-12-12T06:30:00Z"; "" = now
  std::string heatcover_version;   // "" = this build's version
  std::vector<std::string> command_line;
  std::string options_json;        // a JSON object as text; "" = "{}"
  std::vector<RecordedInput> inputs;
  std::string grid_crs_wkt;
  double cell_size_m = 40;
  RoutesDocument routes;           // algorithm, totals (R, sigma, length), routes, waypoints
  // Launch point of each UAV (index = position in routes.uavs); empty = waypoint 0.
  std::vector<std::pair<double, double>> launch_lonlat;
  std::vector<CellInfo> cells;     // optional; cells_from_heat() fills it
  double upper_bound = -1;         // the plan's bound on R (-1 = not known: NULL)
  // A plan made in flight (plan --resume): the mission it takes over and the time on that
  // mission's clock; the coverage view ignores that mission's waypoints planned after it.
  long long resumes_mission = 0;   // 0 = none
  double resumes_at_s = -1;
};

struct MissionRecordOptions {};

// Throws what append_mission would before writing anything (a directory or device, a missing
// or read-only folder, a read-only file, a lock, not a mission record, a newer schema); a
// missing file in a writable folder passes (it is created on append). Lets `plan` and `run`
// refuse a bad --record before any work.
void check_record_appendable(const std::string& record_path);

// Appends one mission (creates the file as a GeoPackage when absent) in one SQLite
// transaction: a crash or kill leaves the file as it was before the call. Returns the new
// mission id. Throws Error(Output) when the file cannot be written, Error(Data) when it
// exists but is not a heatcover mission record (or has a newer schema).
long long append_mission(const std::string& record_path, const MissionRecord& mission,
                         const MissionRecordOptions& options = {});

// ---- coverage over missions (README "Mission record", the `coverage` view) ----------
// One row per cell searched: the waypoint that first covered it (by mission, then eta).
struct CoveredCell {
  int row = 0, col = 0;
  long long mission = 0;
  int uav = 0, sortie = 1, seq = 0;
  std::string kind;
  double reward = 0, eta_s = 0, lon = 0, lat = 0;
  std::string created_utc;
  int times_covered = 1;  // launch/cover waypoints on this cell (1 when no cell is searched twice)
};
std::vector<CoveredCell> read_coverage(const std::string& record_path);

struct MissionProgress {
  long long mission = 0;      // 0 = all missions
  long cells = 0;             // cells first searched by it
  double reward = 0;          // R of those cells
  double heat_total = -1;     // sum of the positive rewards of its heat map (-1: no cells recorded)
  double upper_bound = -1;    // the plan's bound (-1: not recorded); overall: the sum
};
// Per mission, then the overall row (mission 0).
std::vector<MissionProgress> record_progress(const std::string& record_path);

// The coverage view as a polygon layer (cell squares in WGS84, a QGIS default style in
// layer_styles for GeoPackage), written atomically. Format from the extension or `format`.
void write_coverage_layer(const std::string& record_path, const std::string& output, const std::string& format,
                          bool overwrite);

// Where each UAV of a mission is at time t_s on its clock (linear between waypoints, held
// over hovers), with what it has left: one row per UAV airborne at t_s.
struct UavPositionAt {
  int uav = 0, sortie = 1;
  double lon = 0, lat = 0;
  double flown_m = 0;
  std::string endurance_left;  // "3214.5m" or "540.0s" (the budget's kind), empty if unknown
};
std::vector<UavPositionAt> positions_at(const std::string& record_path, long long mission, double t_s);
// The id of the last mission in the record.
long long last_mission(const std::string& record_path);

struct MissionSummary {
  long long id = 0;
  std::string created_utc;
  std::string algorithm;
  int uav_count = 0;
  double total_reward = 0;
  double cover_rate = 0;
  double total_length_m = 0;
  std::string inputs;   // "role=path" list
};

// Reads the record with the SQLite C API (read-only). Throws Error(Input/Data) naming it.
std::vector<MissionSummary> list_missions(const std::string& record_path);
// One mission as a JSON document: the mission row, inputs, UAVs (and their waypoints when
// with_waypoints). Throws Error(Data) when the id is not in the record.
std::string mission_json(const std::string& record_path, long long id, bool with_waypoints);

}  // namespace heatcover::out
