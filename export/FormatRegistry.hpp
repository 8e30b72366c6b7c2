#pragma once
// The formats `heatcover export` writes, in one table: name (the -of value and the id),
// aliases, file extensions, a one-line summary, whether it writes one file per UAV, and
// its writer. export_routes(), export_all(), `export --help`, `export --formats` and the
// "unknown format" messages all read it. The product's formats are registered in
// export/Formats.cpp, one line each; register_export_format() adds more from outside
// the library (a test, a plug-in linked into the program) before exporting starts.
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "export/Export.hpp"

namespace heatcover::out {

class DemSampler;

// What a writer is given: the routes, the UAVs selected by --uav, the target the user
// named (for messages: the writer writes to the temporary path it is handed), the options
// and the DEM (nullptr without --dem).
struct ExportJob {
  const RoutesDocument& routes;
  const std::vector<const UavRoute*>& uavs;
  const std::string& target;
  const ExportOptions& options;
  const DemSampler* dem;
};

struct ExportFormat {
  std::string name;                     // "kml": the -of value and the format's id
  std::vector<std::string> aliases;     // other -of values ("libkml")
  std::vector<std::string> extensions;  // lower case, no dot; the first is the one written
  std::string summary;                  // one line for help texts
  // One file per UAV (per UAV and sortie), written by uav_text; otherwise one file for
  // every selected UAV, written by write_file.
  bool per_uav = false;
  // Single-file formats: writes the whole job to path (a temporary file; may be a
  // stdout buffer without the format's extension).
  std::function<void(const ExportJob& job, const std::string& path)> write_file;
  // Per-UAV formats: the text of one UAV's file.
  std::function<std::string(const ExportJob& job, const UavRoute& uav)> uav_text;
  // Per-UAV formats with a waypoint ceiling (export/WaypointCeiling.hpp), instead of
  // uav_text: the files of one UAV, one per consecutive mission, and how many there are
  // (from the routes and options alone, so every name is known before writing).
  std::function<std::vector<std::string>(const ExportJob& job, const UavRoute& uav)> uav_files;
  std::function<size_t(const RoutesDocument& routes, const UavRoute& uav, const ExportOptions& options)> uav_file_count;

  const std::string& extension() const { return extensions.front(); }
};

// Adds a format after those already registered. Throws Error(Internal) for an empty name,
// no extension, a missing writer, or a name, alias or extension another format already has
// (case-insensitive). Not thread-safe: register before exporting (static
// initialisation is fine).
void register_export_format(ExportFormat format);
// Every format, in registration order (references stay valid when more are registered).
const std::deque<ExportFormat>& export_formats();
// The format whose name, alias or extension is text (case-insensitive), or nullptr.
const ExportFormat* find_export_format(const std::string& text);
// "kml, gpx, plan, waypoints, gpkg, geojson" (registration order).
std::string export_format_list(const std::string& separator = ", ");
// One line per format: name, extensions, files, summary (`export --help`, `--formats`).
std::string export_formats_help();

// The product's formats, one line each (export/Formats.cpp); read once by the registry,
// before any format registered with register_export_format().
std::deque<ExportFormat> builtin_export_formats();

}  // namespace heatcover::out
