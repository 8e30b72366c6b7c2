#pragma once
// The per-format writers behind export_routes(). Each writes to a path it is given (a
// temporary file of an AtomicOutput); none prints or exits.
#include <string>
#include <vector>

#include "export/Export.hpp"
#include "export/Dji.hpp"
#include "export/MissionItems.hpp"
#include "export/WaypointCeiling.hpp"

namespace heatcover::out {

class DemSampler;

// QGroundControl .plan (file version 1, mission version 2, geoFence 2, rallyPoints 2),
// built with CPLJSONObject.
std::string qgc_plan_text(const UavMission& mission, Firmware firmware,
                          const decltype(RoutesDocument::no_fly)& no_fly);
// QGC WPL 110: header, home on row 0, then the mission items; TAB-separated, 12 fields.
std::string wpl_text(const UavMission& mission);

// DJI WPML (export/DjiWpml.cpp): template.kml and waylines.wpml of one mission part (stem
// names the photos), and the KMZ (ZIP) holding both; Error(Output) naming target on failure.
std::string dji_template_kml(const PartMission& mission, const DjiProfile& profile, const std::string& stem);
std::string dji_waylines_wpml(const PartMission& mission, const DjiProfile& profile, const std::string& stem);
std::string dji_kmz_bytes(const PartMission& mission, const DjiProfile& profile, const std::string& stem,
                          const std::string& target);

// Litchi CSV (export/Litchi.cpp): the header line (no newline) and one mission part's file.
// Error(Data) for an altitude outside -200..500 m; a speed over 15 m/s is written as 15 (warning).
constexpr double kLitchiMinAltitude_m = -200, kLitchiMaxAltitude_m = 500, kLitchiMaxSpeed_mps = 15;
std::string litchi_header();
std::string litchi_csv_text(const PartMission& mission, int uav);

void write_kml(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
               const std::string& path, const std::string& target, const ExportOptions& options,
               const DemSampler* dem);
void write_gpx(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
               const std::string& path, const std::string& target, const ExportOptions& options,
               const DemSampler* dem);
void write_gpkg(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
                const std::string& path, const std::string& target, const ExportOptions& options,
               const DemSampler* dem);

// Flight altitude of a waypoint: relative (altitude) or AMSL (DEM + altitude).
double waypoint_altitude_m(const RoutePoint& p, double altitude_m, const ExportOptions& options,
                           const DemSampler* dem);

// Writes text to path; throws Error(Output) naming target on failure.
void write_text_file(const std::string& path, const std::string& text,
                     const std::string& target);

}  // namespace heatcover::out
