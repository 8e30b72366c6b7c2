// DJI WPML KMZ writer (`export -of dji`): a ZIP holding wpmz/template.kml (the waypoint
// template DJI Pilot 2 / DJI Fly show and edit) and wpmz/waylines.wpml (the wayline the
// aircraft executes), KML 2.2 with the wpml namespace of DJI's WPML specification (Cloud API
// documentation: template.kml, waylines.wpml, common elements). The ZIP is written with
// GDAL's CPLCreateZip into /vsimem/ and returned as bytes (written atomically by the caller).
#include <cpl_conv.h>
#include <cpl_vsi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "export/Writers.hpp"

namespace heatcover::out {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Shortest text of v with at most `decimals` decimals ("40", "12.5", "-72.123456789").
std::string num(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

class Xml {
 public:
  Xml() { text_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"; }
  void open(const std::string& tag, const std::string& attributes = "") {
    line("<" + tag + (attributes.empty() ? "" : " " + attributes) + ">");
    tags_.push_back(tag);
  }
  void close() {
    const std::string tag = tags_.back();
    tags_.pop_back();
    line("</" + tag + ">");
  }
  void leaf(const std::string& tag, const std::string& value) { line("<" + tag + ">" + escape(value) + "</" + tag + ">"); }
  void leaf(const std::string& tag, double value, int decimals = 3) { leaf(tag, num(value, decimals)); }
  void leaf_int(const std::string& tag, long long value) { leaf(tag, std::to_string(value)); }
  const std::string& text() const { return text_; }

 private:
  void line(const std::string& s) { text_ += std::string(2 * tags_.size(), ' ') + s + "\n"; }
  std::string text_;
  std::vector<std::string> tags_;
};

const char* kNamespaces = "xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:wpml=\"http://www.dji.com/wpmz/1.0.2\"";

const char* finish_action(PartFinish f) {
  switch (f) {
    case PartFinish::GoHome: return "goHome";
    case PartFinish::Land: return "autoLand";
    case PartFinish::Hover: return "noAction";
  }
  return "noAction";
}

void mission_config(Xml& x, const PartMission& m, const DjiProfile& p) {
  x.open("wpml:missionConfig");
  x.leaf("wpml:flyToWaylineMode", "safely");
  x.leaf("wpml:finishAction", finish_action(m.finish));
  x.leaf("wpml:exitOnRCLost", "executeLostAction");
  x.leaf("wpml:executeRCLostAction", "goBack");
  // Ranges of the specification: take-off security height [2, 1500] m, transitional speed
  // (0, 15] m/s; the return climbs to the UAV's layer (at least 20 m, DJI's lowest RTH).
  x.leaf("wpml:takeOffSecurityHeight", std::clamp(m.altitude_m, 2.0, 1500.0));
  x.leaf("wpml:globalTransitionalSpeed", std::min(m.speed_mps, 15.0));
  x.leaf("wpml:globalRTHHeight", std::clamp(m.altitude_m, 20.0, 1500.0));
  x.open("wpml:droneInfo");
  x.leaf_int("wpml:droneEnumValue", p.drone->drone_enum);
  x.leaf_int("wpml:droneSubEnumValue", p.drone->drone_sub_enum);
  x.close();
  if (p.drone->payload_enum >= 0) {
    x.open("wpml:payloadInfo");
    x.leaf_int("wpml:payloadEnumValue", p.drone->payload_enum);
    x.leaf_int("wpml:payloadSubEnumValue", 0);
    x.leaf_int("wpml:payloadPositionIndex", 0);
    x.close();
  }
  x.close();
}

void point(Xml& x, const PartWaypoint& w) {
  x.open("Point");
  x.leaf("coordinates", num(w.lon, 9) + "," + num(w.lat, 9));
  x.close();
}

void take_photo(Xml& x, int action_id, const std::string& suffix) {
  x.open("wpml:action");
  x.leaf_int("wpml:actionId", action_id);
  x.leaf("wpml:actionActuatorFunc", "takePhoto");
  x.open("wpml:actionActuatorFuncParam");
  x.leaf("wpml:fileSuffix", suffix);
  x.leaf_int("wpml:payloadPositionIndex", 0);
  x.close();
  x.close();
}

// The waypoint's actions: on arrival the photo (--camera) then the hold; with distance
// photos on the leg leaving it, one takePhoto every photo_spacing_m to the next waypoint.
void action_groups(Xml& x, const PartWaypoint& w, int index, int& group_id, const std::string& stem) {
  if (w.photo || w.hold_s > 0) {
    x.open("wpml:actionGroup");
    x.leaf_int("wpml:actionGroupId", group_id++);
    x.leaf_int("wpml:actionGroupStartIndex", index);
    x.leaf_int("wpml:actionGroupEndIndex", index);
    x.leaf("wpml:actionGroupMode", "sequence");
    x.open("wpml:actionTrigger");
    x.leaf("wpml:actionTriggerType", "reachPoint");
    x.close();
    int action = 0;
    if (w.photo) take_photo(x, action++, stem + "-wp" + std::to_string(w.seq));
    if (w.hold_s > 0) {
      x.open("wpml:action");
      x.leaf_int("wpml:actionId", action++);
      x.leaf("wpml:actionActuatorFunc", "hover");
      x.open("wpml:actionActuatorFuncParam");
      x.leaf("wpml:hoverTime", w.hold_s);
      x.close();
      x.close();
    }
    x.close();
  }
  if (w.photo_spacing_m > 0) {
    x.open("wpml:actionGroup");
    x.leaf_int("wpml:actionGroupId", group_id++);
    x.leaf_int("wpml:actionGroupStartIndex", index);
    x.leaf_int("wpml:actionGroupEndIndex", index + 1);
    x.leaf("wpml:actionGroupMode", "sequence");
    x.open("wpml:actionTrigger");
    x.leaf("wpml:actionTriggerType", "multipleDistance");
    x.leaf("wpml:actionTriggerParam", w.photo_spacing_m, 2);
    x.close();
    take_photo(x, 0, stem + "-leg" + std::to_string(w.seq));
    x.close();
  }
}

const char* kTurnMode = "toPointAndStopWithDiscontinuityCurvature";  // straight legs, stop at each waypoint

}  // namespace

std::string dji_template_kml(const PartMission& m, const DjiProfile& p, const std::string& stem) {
  Xml x;
  x.open("kml", kNamespaces);
  x.open("Document");
  x.leaf("wpml:author", "heatcover");
  mission_config(x, m, p);
  x.open("Folder");
  x.leaf("wpml:templateType", "waypoint");
  x.leaf_int("wpml:templateId", 0);
  x.open("wpml:waylineCoordinateSysParam");
  x.leaf("wpml:coordinateMode", "WGS84");
  x.leaf("wpml:heightMode", "relativeToStartPoint");
  x.close();
  x.leaf("wpml:autoFlightSpeed", m.speed_mps);
  if (p.drone->payload_enum >= 0) {
    x.open("wpml:payloadParam");
    x.leaf_int("wpml:payloadPositionIndex", 0);
    x.leaf("wpml:imageFormat", p.drone->image_format);
    x.close();
  }
  x.leaf("wpml:globalHeight", m.waypoints.front().height_m, 2);
  x.leaf("wpml:gimbalPitchMode", "manual");
  x.open("wpml:globalWaypointHeadingParam");
  x.leaf("wpml:waypointHeadingMode", "followWayline");
  x.close();
  x.leaf("wpml:globalWaypointTurnMode", kTurnMode);
  x.leaf_int("wpml:globalUseStraightLine", 1);
  int group_id = 0;
  for (size_t i = 0; i < m.waypoints.size(); ++i) {
    const PartWaypoint& w = m.waypoints[i];
    x.open("Placemark");
    point(x, w);
    x.leaf_int("wpml:index", static_cast<long long>(i));
    x.leaf("wpml:ellipsoidHeight", w.height_m, 2);
    x.leaf("wpml:height", w.height_m, 2);
    x.leaf_int("wpml:useGlobalHeight", 0);
    x.leaf_int("wpml:useGlobalSpeed", 1);
    x.leaf_int("wpml:useGlobalHeadingParam", 1);
    x.leaf_int("wpml:useGlobalTurnParam", 1);
    action_groups(x, w, static_cast<int>(i), group_id, stem);
    x.close();
  }
  x.close();
  x.close();
  x.close();
  return x.text();
}

std::string dji_waylines_wpml(const PartMission& m, const DjiProfile& p, const std::string& stem) {
  Xml x;
  x.open("kml", kNamespaces);
  x.open("Document");
  mission_config(x, m, p);
  x.open("Folder");
  x.leaf_int("wpml:templateId", 0);
  x.leaf("wpml:executeHeightMode", "relativeToStartPoint");
  x.leaf_int("wpml:waylineId", 0);
  x.leaf("wpml:autoFlightSpeed", m.speed_mps);
  int group_id = 0;
  for (size_t i = 0; i < m.waypoints.size(); ++i) {
    const PartWaypoint& w = m.waypoints[i];
    x.open("Placemark");
    point(x, w);
    x.leaf_int("wpml:index", static_cast<long long>(i));
    x.leaf("wpml:executeHeight", w.height_m, 2);
    x.leaf("wpml:waypointSpeed", m.speed_mps);
    x.open("wpml:waypointHeadingParam");
    x.leaf("wpml:waypointHeadingMode", "followWayline");
    x.close();
    x.open("wpml:waypointTurnParam");
    x.leaf("wpml:waypointTurnMode", kTurnMode);
    x.leaf_int("wpml:waypointTurnDampingDist", 0);
    x.close();
    action_groups(x, w, static_cast<int>(i), group_id, stem);
    x.close();
  }
  x.close();
  x.close();
  x.close();
  return x.text();
}

std::string dji_kmz_bytes(const PartMission& m, const DjiProfile& p, const std::string& stem,
                          const std::string& target) {
  static int counter = 0;
  const std::string mem = "/vsimem/heatcover-kmz-" + std::to_string(++counter) + ".kmz";
  struct Zip {
    void* handle = nullptr;
    std::string path;
    ~Zip() {
      if (handle) CPLCloseZip(handle);
      VSIUnlink(path.c_str());
    }
  } zip{CPLCreateZip(mem.c_str(), nullptr), mem};
  auto check = [&](bool ok) {
    if (!ok) fail(ExitCode::Output, target, "cannot write the KMZ: " + std::string(CPLGetLastErrorMsg()));
  };
  check(zip.handle != nullptr);
  const std::pair<const char*, std::string> entries[] = {{"wpmz/template.kml", dji_template_kml(m, p, stem)},
                                                         {"wpmz/waylines.wpml", dji_waylines_wpml(m, p, stem)}};
  for (const auto& [name, text] : entries) {
    check(CPLCreateFileInZip(zip.handle, name, nullptr) == CE_None);
    check(CPLWriteFileInZip(zip.handle, text.data(), static_cast<int>(text.size())) == CE_None);
    check(CPLCloseFileInZip(zip.handle) == CE_None);
  }
  void* h = zip.handle;
  zip.handle = nullptr;
  check(CPLCloseZip(h) == CE_None);
  vsi_l_offset size = 0;
  GByte* data = VSIGetMemFileBuffer(mem.c_str(), &size, FALSE);
  check(data != nullptr && size > 0);
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace heatcover::out
