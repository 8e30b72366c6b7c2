// QGroundControl .plan writer. The JSON is built with GDAL's CPLJSONObject; json-c (which
// CPLJSONObject wraps) is used directly only for what CPLJSONObject 3.6 cannot do: a null
// inside an array (QGC writes an unset yaw as null) and the number format.
#include <cpl_json.h>
#include <json-c/json.h>

#include <cmath>

#include "export/JsonText.hpp"
#include "export/Writers.hpp"

namespace heatcover::out {
namespace {

void add_number_or_null(CPLJSONArray& array, double v) {
  if (std::isfinite(v))
    array.Add(v);
  else
    json_object_array_add(static_cast<json_object*>(array.GetInternalHandle()), nullptr);
}

// Object members go through json-c like array elements so that "Altitude" and params[6]
// print identically (QGC compares them).
void add_double(CPLJSONObject& o, const char* name, double v) { add_json_double(o, name, v); }

CPLJSONObject simple_item(const MissionItem& item, int jump_id, const UavMission& m) {
  CPLJSONObject o;
  o.Add("type", "SimpleItem");
  o.Add("autoContinue", true);
  o.Add("command", item.command);
  o.Add("doJumpId", jump_id);
  o.Add("frame", item.frame);
  CPLJSONArray params;
  for (double p : item.params) add_number_or_null(params, p);
  o.Add("params", params);
  if (item.has_position()) {
    // QGC's altitude trio: mode 1 = relative to launch, 2 = absolute (AMSL).
    add_double(o, "Altitude", item.params[6]);
    o.Add("AltitudeMode", m.amsl ? 2 : 1);
    o.AddNull("AMSLAltAboveTerrain");
  }
  return o;
}

}  // namespace

std::string qgc_plan_text(const UavMission& m, Firmware firmware,
                          const decltype(RoutesDocument::no_fly)& no_fly) {
  CPLJSONObject root;
  root.Add("fileType", "Plan");
  root.Add("version", 1);
  root.Add("groundStation", "QGroundControl");

  CPLJSONObject mission;
  mission.Add("version", 2);
  mission.Add("firmwareType", firmware == Firmware::Px4 ? mav::kAutopilotPx4 : mav::kAutopilotArduPilot);
  mission.Add("vehicleType", mav::kTypeQuadrotor);
  add_double(mission, "cruiseSpeed", m.speed_mps);
  add_double(mission, "hoverSpeed", m.speed_mps);
  mission.Add("globalPlanAltitudeMode", m.amsl ? 2 : 1);
  CPLJSONArray home;
  home.Add(m.home_lat);
  home.Add(m.home_lon);
  home.Add(m.home_alt_amsl_m);
  mission.Add("plannedHomePosition", home);
  CPLJSONArray items;
  int jump_id = 1;
  for (const auto& item : m.items) items.Add(simple_item(item, jump_id++, m));
  mission.Add("items", items);
  root.Add("mission", mission);

  // No-fly zones as exclusion polygons (outer rings; QGC polygons are not closed).
  CPLJSONObject fence;
  fence.Add("version", 2);
  fence.Add("circles", CPLJSONArray());
  CPLJSONArray polygons;
  for (const auto& zone : no_fly) {
    if (zone.empty()) continue;
    auto ring = zone.front();
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3) continue;
    CPLJSONObject poly;
    poly.Add("inclusion", false);
    poly.Add("version", 1);
    CPLJSONArray vertices;
    for (const auto& [lon, lat] : ring) {
      CPLJSONArray v;
      v.Add(lat);
      v.Add(lon);
      vertices.Add(v);
    }
    poly.Add("polygon", vertices);
    polygons.Add(poly);
  }
  fence.Add("polygons", polygons);
  root.Add("geoFence", fence);

  CPLJSONObject rally;
  rally.Add("version", 2);
  rally.Add("points", CPLJSONArray());
  root.Add("rallyPoints", rally);

  return json_text(root) + "\n";
}

}  // namespace heatcover::out
