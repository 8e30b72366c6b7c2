#pragma once
// The DJI aircraft `export -of dji` writes for (--dji-drone) and the two DJI apps that fly
// the KMZ (--dji-app): DJI Pilot 2 (enterprise aircraft) and DJI Fly (consumer aircraft).
// Enum values: DJI Cloud API "Product Support" (droneEnumValue / droneSubEnumValue and the
// camera's payloadEnumValue); mini4 from files DJI Fly writes (docs/fly-dji-litchi.md).
#include <string>
#include <vector>

#include "export/Export.hpp"

namespace heatcover::out {

enum class DjiApp { Pilot2, Fly };

struct DjiDrone {
  std::string name;      // --dji-drone value
  std::string label;     // "Matrice 30T"
  int drone_enum = 0;    // wpml:droneEnumValue
  int drone_sub_enum = 0;
  int payload_enum = -1;  // wpml:payloadEnumValue of the camera written; -1: no payloadInfo
  DjiApp app = DjiApp::Pilot2;
  std::string image_format;  // wpml:imageFormat of the template's payloadParam ("wide", "wide,ir")
};

// Every aircraft, in the order `--help` lists them.
const std::vector<DjiDrone>& dji_drones();
// "m30, m30t, ..." for messages and help.
std::string dji_drone_list();

// What one export writes for: the aircraft and its app.
struct DjiProfile {
  const DjiDrone* drone = nullptr;
  DjiApp app = DjiApp::Pilot2;
};
// From options.dji_drone / dji_app: "" drone = the app's default (pilot2: m3t, fly: mini4);
// "" app = the drone's. Throws Error(Usage) for an unknown name or a drone the app does
// not fly.
DjiProfile dji_profile(const ExportOptions& options);
const char* dji_app_name(DjiApp app);

// Waypoints per mission when --max-waypoints is not given: DJI Pilot 2 65535 (the WPML
// index range), DJI Fly 99, Litchi 99.
constexpr int kPilot2MaxWaypoints = 65535;
constexpr int kDjiFlyMaxWaypoints = 99;
constexpr int kLitchiMaxWaypoints = 99;

}  // namespace heatcover::out
