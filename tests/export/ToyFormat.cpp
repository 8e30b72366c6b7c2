// Export formats from outside the library, as a new format would be added: its writer in
// its own source file and one registration line each. Test-only: the product never sees them.
#include "export/FormatRegistry.hpp"
#include "export/Writers.hpp"

namespace heatcover::out::test {
namespace {

// One file for the selected UAVs: "uav,seq,lon,lat" rows.
void write_toy_csv(const ExportJob& job, const std::string& path) {
  std::string text = "uav,seq,lon,lat\n";
  for (const auto* u : job.uavs)
    for (const auto& p : u->points)
      text += std::to_string(u->uav) + "," + std::to_string(p.seq) + "," + std::to_string(p.lon) + "," +
              std::to_string(p.lat) + "\n";
  write_text_file(path, text, job.target);
}

// One file per UAV: its waypoint count.
std::string toy_uav_text(const ExportJob&, const UavRoute& u) {
  return "uav " + std::to_string(u.uav) + ": " + std::to_string(u.points.size()) + " waypoints\n";
}

// The registration lines.
[[maybe_unused]] const bool registered_csv = (register_export_format({"toy-csv", {"toycsv"}, {"toy"}, "test-only waypoint table", false, write_toy_csv, nullptr, nullptr, nullptr}), true);
[[maybe_unused]] const bool registered_uav = (register_export_format({"toy-uav", {}, {"toyuav"}, "test-only per-UAV summary", true, nullptr, toy_uav_text, nullptr, nullptr}), true);

}  // namespace
}  // namespace heatcover::out::test
