// routes.geojson writer (OGR's GeoJSON driver, RFC7946=YES) and reader (CPLJSONDocument).
// Fleet totals travel as foreign members of the FeatureCollection, written through the
// driver's NATIVE_DATA layer option so that OGR itself produces the whole document.
#include "export/RoutesGeoJson.hpp"

#include <cpl_json.h>
#include <cpl_string.h>
#include <cpl_vsi.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/AtomicOutput.hpp"
#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Version.hpp"
#include "geo/Gdal.hpp"
#include "geo/StagedWrite.hpp"

namespace heatcover::out {
namespace {

// Format marker so readers can refuse files that are not heatcover routes.
// 2: a `sortie` property on every feature (--sorties); version 1 files read as sortie 1.
constexpr int kRoutesVersion = 2;

void add_field(OGRLayer* layer, const char* name, OGRFieldType type,
               const std::string& path) {
  geo::create_field(layer, name, type, path);
}

CPLJSONObject collection_members(const RoutesDocument& doc) {
  CPLJSONObject o;
  o.Add("type", "FeatureCollection");
  o.Add("heatcover_routes", kRoutesVersion);
  o.Add("heatcover_version", doc.heatcover_version.empty() ? version_string() : doc.heatcover_version);
  o.Add("algorithm", doc.algorithm);
  {
    std::vector<int> ids;
    for (const auto& u : doc.uavs)
      if (std::find(ids.begin(), ids.end(), u.uav) == ids.end()) ids.push_back(u.uav);
    o.Add("uav_count", static_cast<int>(ids.size()));
  }
  o.Add("total_reward", doc.total_reward);
  o.Add("cover_rate", doc.cover_rate);
  o.Add("total_length_m", doc.total_length_m);
  o.Add("cell_size_m", doc.cell_size_m);
  o.Add("speed_mps", doc.speed_mps);
  o.Add("hover_s", doc.hover_s);
  o.Add("altitude_m", doc.altitude_m);
  o.Add("return_to_launch", doc.return_to_launch);
  if (!doc.vehicle.empty()) o.Add("vehicle", doc.vehicle);
  if (doc.min_separation_m >= 0) o.Add("min_separation_m", doc.min_separation_m);
  if (doc.sorties > 1) {
    o.Add("sorties", doc.sorties);
    o.Add("turnaround_s", doc.turnaround_s);
    o.Add("day_s", doc.day_s);
    CPLJSONArray by_sortie, by_time;
    for (double r : doc.reward_by_sortie) by_sortie.Add(r);
    for (double r : doc.reward_by_time) by_time.Add(r);
    o.Add("reward_by_sortie", by_sortie);
    o.Add("reward_by_time", by_time);
  }
  if (!doc.detection.model.empty()) {
    // ---- detection members
    CPLJSONObject d;
    d.Add("model", doc.detection.model);
    if (doc.detection.pod >= 0) d.Add("pod", doc.detection.pod);
    if (doc.detection.sweep_width_m >= 0) d.Add("sweep_width_m", doc.detection.sweep_width_m);
    if (!doc.detection.sweep_width_by_class.empty()) {
      CPLJSONObject by;
      for (const auto& [name, w] : doc.detection.sweep_width_by_class) by.Add(name, w);
      d.Add("sweep_width_by_class", by);
    }
    d.Add("subject", doc.detection.subject);
    o.Add("detection", d);
    o.Add("expected_reward", doc.expected_reward);
    if (doc.pos >= 0) o.Add("pos", doc.pos);
  }
  CPLJSONArray zones;
  for (const auto& polygon : doc.no_fly) {
    CPLJSONArray rings;
    for (const auto& ring : polygon) {
      CPLJSONArray pts;
      for (const auto& p : ring) {
        CPLJSONArray xy;
        xy.Add(p.first);
        xy.Add(p.second);
        pts.Add(xy);
      }
      rings.Add(pts);
    }
    zones.Add(rings);
  }
  o.Add("no_fly", zones);
  if (doc.wind_speed_mps >= 0) {
    CPLJSONObject w;
    w.Add("speed_mps", doc.wind_speed_mps);
    if (doc.wind_worst_case) w.Add("worst_case", true);
    else w.Add("from_deg", doc.wind_from_deg);
    o.Add("wind", w);
  }
  return o;
}

}  // namespace

void write_routes_geojson(const RoutesDocument& doc, const std::string& path,
                          const RoutesWriteOptions& options) {
  const DefaultStage stage("plan");
  AtomicOutput out(path, options.overwrite);
  write_routes_geojson_to(doc, out.temp_path(), path);
  out.commit();
}

void write_routes_geojson_to(const RoutesDocument& doc, const std::string& temp_path, const std::string& path) {
  const DefaultStage stage("plan");
  geo::init_gdal();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GeoJSON");
  if (!drv) fail(ExitCode::Internal, path, "GDAL has no GeoJSON driver");
  geo::clear_gdal_error();
  geo::GdalStaging staged(temp_path, "GeoJSON");
  geo::DatasetPtr ds(drv->Create(staged.path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) fail(ExitCode::Output, path, "cannot create GeoJSON: " + geo::last_gdal_error());

  OGRSpatialReference wgs = geo::wgs84();
  CPLStringList lco;
  lco.SetNameValue("RFC7946", "YES");
  lco.SetNameValue("COORDINATE_PRECISION", "7");  // 1 cm: exports match this file to 1e-7 degrees
  lco.SetNameValue("NATIVE_MEDIA_TYPE", "application/vnd.geo+json");
  lco.SetNameValue("NATIVE_DATA", collection_members(doc).Format(CPLJSONObject::PrettyFormat::Plain).c_str());
  OGRLayer* layer = ds->CreateLayer("routes", &wgs, wkbUnknown, lco.List());
  if (!layer) fail(ExitCode::Output, path, "cannot create layer: " + geo::last_gdal_error());

  // One schema for both feature kinds; fields that do not apply stay unset and the
  // driver leaves them out of that feature's properties.
  add_field(layer, "uav", OFTInteger, path);
  add_field(layer, "sortie", OFTInteger, path);
  add_field(layer, "algorithm", OFTString, path);
  add_field(layer, "length_m", OFTReal, path);
  add_field(layer, "endurance_m", OFTReal, path);
  add_field(layer, "endurance_s", OFTReal, path);
  add_field(layer, "reserve_m", OFTReal, path);
  add_field(layer, "reserve_s", OFTReal, path);
  add_field(layer, "site", OFTString, path);
  add_field(layer, "farthest_m", OFTReal, path);
  add_field(layer, "layer_m", OFTReal, path);
  add_field(layer, "start_s", OFTReal, path);
  add_field(layer, "reward", OFTReal, path);
  add_field(layer, "covered_cells", OFTInteger, path);
  add_field(layer, "duration_s", OFTReal, path);
  add_field(layer, "seq", OFTInteger, path);
  add_field(layer, "row", OFTInteger, path);
  add_field(layer, "col", OFTInteger, path);
  add_field(layer, "kind", OFTString, path);
  add_field(layer, "cum_length_m", OFTReal, path);
  add_field(layer, "eta_s", OFTReal, path);
  // Wind and launch spacing: declared only when written, so files without them keep their schema.
  bool wind = false, landing = false;
  for (const UavRoute& u : doc.uavs) wind = wind || u.flight_time_s >= 0, landing = landing || u.land_s >= 0;
  if (wind) {
    add_field(layer, "flight_time_s", OFTReal, path);
    add_field(layer, "worst_wind_from_deg", OFTReal, path);
    add_field(layer, "ground_speed_mps", OFTReal, path);
  }
  if (landing) {
    add_field(layer, "land_s", OFTReal, path);
    add_field(layer, "hold_s", OFTReal, path);
  }
  const bool detection = !doc.detection.model.empty();
  if (detection) {
    add_field(layer, "expected_reward", OFTReal, path);
    add_field(layer, "pos", OFTReal, path);
    add_field(layer, "pod", OFTReal, path);
    add_field(layer, "pod_cum", OFTReal, path);
  }

  auto create = [&](OGRFeature* f) {
    if (layer->CreateFeature(f) != OGRERR_NONE)
      fail(ExitCode::Output, path, "cannot write feature: " + geo::last_gdal_error());
  };

  for (const UavRoute& u : doc.uavs) {
    geo::FeaturePtr line(OGRFeature::CreateFeature(layer->GetLayerDefn()));
    line->SetField("uav", u.uav);
    line->SetField("sortie", u.sortie);
    line->SetField("algorithm", u.algorithm.c_str());
    line->SetField("length_m", u.length_m);
    line->SetField("endurance_m", u.endurance_m);
    line->SetField("endurance_s", u.endurance_s);
    if (u.reserve_m > 0) line->SetField("reserve_m", u.reserve_m);
    if (u.reserve_s > 0) line->SetField("reserve_s", u.reserve_s);
    if (!u.site.empty()) line->SetField("site", u.site.c_str());
    line->SetField("farthest_m", u.farthest_m);
    line->SetField("layer_m", u.layer_m);
    line->SetField("start_s", u.start_s);
    line->SetField("reward", u.reward);
    line->SetField("covered_cells", u.covered_cells);
    line->SetField("duration_s", u.duration_s);
    if (wind && u.flight_time_s >= 0) line->SetField("flight_time_s", u.flight_time_s);
    if (wind && u.worst_wind_from_deg >= 0) line->SetField("worst_wind_from_deg", u.worst_wind_from_deg);
    if (landing && u.land_s >= 0) line->SetField("land_s", u.land_s);
    if (landing && u.hold_s >= 0) line->SetField("hold_s", u.hold_s);
    if (detection && u.expected_reward >= 0) line->SetField("expected_reward", u.expected_reward);
    if (detection && u.pos >= 0) line->SetField("pos", u.pos);
    OGRLineString ls;
    for (const auto& p : u.points) ls.addPoint(p.lon, p.lat);
    // A LineString needs two positions: a UAV that never left its launch cell gets a
    // zero-length line there.
    if (ls.getNumPoints() == 1) ls.addPoint(u.points[0].lon, u.points[0].lat);
    if (ls.getNumPoints() > 0) line->SetGeometry(&ls);
    create(line.get());
  }
  for (const UavRoute& u : doc.uavs) {
    // Hundreds of thousands of waypoints take seconds to write: honour Ctrl-C per UAV.
    if (cancel_requested()) fail(ExitCode::Interrupted, path, "interrupted");
    for (const RoutePoint& p : u.points) {
      geo::FeaturePtr f(OGRFeature::CreateFeature(layer->GetLayerDefn()));
      f->SetField("uav", p.uav);
      f->SetField("sortie", p.sortie);
      f->SetField("seq", p.seq);
      f->SetField("row", p.row);
      f->SetField("col", p.col);
      f->SetField("kind", p.kind.c_str());
      f->SetField("reward", p.reward);
      f->SetField("cum_length_m", p.cum_length_m);
      f->SetField("eta_s", p.eta_s);
      if (wind && p.ground_speed_mps >= 0) f->SetField("ground_speed_mps", p.ground_speed_mps);
      if (detection && p.pod >= 0) f->SetField("pod", p.pod);
      if (detection && p.pod_cum >= 0) f->SetField("pod_cum", p.pod_cum);
      OGRPoint pt(p.lon, p.lat);
      f->SetGeometry(&pt);
      create(f.get());
    }
  }
  ds.reset();  // flushes and closes the file
  staged.finish(path);
}

namespace {

// The parsing helpers; their errors name the file read_routes_geojson opened (ScopedPath).
struct Reader {
  [[noreturn]] void bad(const std::string& what) const { fail_here(ExitCode::Data, what); }

  double number(const CPLJSONObject& o, const std::string& key, const std::string& where,
                bool required = true, double fallback = 0) const {
    const CPLJSONObject v = o.GetObj(key);
    if (!v.IsValid() || v.GetType() == CPLJSONObject::Type::Null) {
      if (required) bad(where + ": property '" + key + "' is missing");
      return fallback;
    }
    const auto t = v.GetType();
    if (t != CPLJSONObject::Type::Integer && t != CPLJSONObject::Type::Long &&
        t != CPLJSONObject::Type::Double)
      bad(where + ": property '" + key + "' is not a number");
    const double d = v.ToDouble();
    if (!std::isfinite(d)) bad(where + ": property '" + key + "' is not finite");
    return d;
  }
  int integer(const CPLJSONObject& o, const std::string& key, const std::string& where) const {
    const double d = number(o, key, where);
    if (d != std::floor(d) || std::fabs(d) > 2e9) bad(where + ": property '" + key + "' is not an integer");
    return static_cast<int>(d);
  }
  std::string text(const CPLJSONObject& o, const std::string& key, const std::string& where,
                   bool required = true) const {
    const CPLJSONObject v = o.GetObj(key);
    if (!v.IsValid() || v.GetType() != CPLJSONObject::Type::String) {
      if (required) bad(where + ": property '" + key + "' is missing or not a string");
      return {};
    }
    return v.ToString();
  }
  std::pair<double, double> position(const CPLJSONArray& a, const std::string& where) const {
    if (!a.IsValid() || a.Size() < 2) bad(where + ": position is not [lon, lat]");
    const double lon = a[0].ToDouble(NAN), lat = a[1].ToDouble(NAN);
    if (!std::isfinite(lon) || !std::isfinite(lat)) bad(where + ": position is not a pair of numbers");
    if (!(lon >= -180 && lon <= 180 && lat >= -90 && lat <= 90))
      bad(where + ": position outside lon [-180, 180] / lat [-90, 90]");
    return {lon, lat};
  }
};

// The top-level "wind" member (--wind), when there is one.
void read_wind(const Reader& rd, const CPLJSONObject& root, RoutesDocument& doc) {
  const CPLJSONObject w = root.GetObj("wind");
  if (!w.IsValid() || w.GetType() != CPLJSONObject::Type::Object) return;
  doc.wind_speed_mps = rd.number(w, "speed_mps", "collection: wind");
  if (doc.wind_speed_mps < 0) rd.bad("collection: wind: speed_mps must not be negative");
  doc.wind_worst_case = w.GetBool("worst_case", false);
  doc.wind_from_deg = rd.number(w, "from_deg", "collection: wind", !doc.wind_worst_case);
}

}  // namespace

namespace {

// The file as JSON (a UTF-8 byte-order mark skipped), its heatcover_routes version checked.
void load_routes_json(const std::string& path, const Reader& rd, CPLJSONDocument& json) {
  const std::string vsi = path == "-" ? std::string("/vsistdin/") : path;
  if (path != "-") {
    VSIStatBufL st;
    if (VSIStatL(vsi.c_str(), &st) != 0) fail_here(ExitCode::Input, "no such file");
    if (VSI_ISDIR(st.st_mode)) fail_here(ExitCode::Input, "is a directory, not a routes file");
  }
  geo::clear_gdal_error();
  {
    // Read whole so that a UTF-8 byte-order mark (Windows editors write one) can be skipped.
    GByte* bytes = nullptr;
    vsi_l_offset size = 0;
    if (!VSIIngestFile(nullptr, vsi.c_str(), &bytes, &size, -1))
      fail_here(ExitCode::Input, "cannot read the file (" + geo::last_gdal_error() + ")");
    std::string text(reinterpret_cast<const char*>(bytes), size_t(size));
    VSIFree(bytes);
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    if (!json.LoadMemory(text))
      fail_here(ExitCode::Input, "not a JSON file (" + geo::last_gdal_error() + ")");
  }
  const CPLJSONObject root = json.GetRoot();
  if (root.GetString("type") != "FeatureCollection") rd.bad("not a GeoJSON FeatureCollection");
  if (!root.GetObj("heatcover_routes").IsValid())
    rd.bad("not a heatcover routes file (no 'heatcover_routes' member; write it with heatcover plan)");
  const int version = root.GetInteger("heatcover_routes");
  if (version < 1 || version > kRoutesVersion)
    rd.bad("routes format version " + std::to_string(version) + " is not supported (expected 1 to " +
           std::to_string(kRoutesVersion) + ")");
}

// The collection's members: totals, the fleet's settings, sorties, wind, detection, no-fly zones.
void read_collection(const Reader& rd, const CPLJSONObject& root, RoutesDocument& doc) {
  doc.algorithm = rd.text(root, "algorithm", "collection", false);
  doc.total_reward = rd.number(root, "total_reward", "collection");
  doc.cover_rate = rd.number(root, "cover_rate", "collection");
  doc.total_length_m = rd.number(root, "total_length_m", "collection");
  doc.cell_size_m = rd.number(root, "cell_size_m", "collection", false, 40);
  doc.speed_mps = rd.number(root, "speed_mps", "collection", false, 15);
  doc.hover_s = rd.number(root, "hover_s", "collection", false, 2);
  doc.altitude_m = rd.number(root, "altitude_m", "collection", false, 40);
  doc.return_to_launch = root.GetBool("return_to_launch", false);
  doc.vehicle = root.GetString("vehicle", "");
  doc.heatcover_version = rd.text(root, "heatcover_version", "collection", false);
  doc.min_separation_m = rd.number(root, "min_separation_m", "collection", false, -1);
  doc.turnaround_s = rd.number(root, "turnaround_s", "collection", false, 0);
  doc.day_s = rd.number(root, "day_s", "collection", false, 0);
  for (const char* key : {"reward_by_sortie", "reward_by_time"}) {
    const CPLJSONArray a = root.GetArray(key);
    if (!a.IsValid()) continue;
    auto& v = std::string(key) == "reward_by_sortie" ? doc.reward_by_sortie : doc.reward_by_time;
    for (int i = 0; i < a.Size(); ++i) {
      const double d = a[i].ToDouble(NAN);
      if (!std::isfinite(d)) rd.bad(std::string("collection: '") + key + "' holds something that is not a number");
      v.push_back(d);
    }
  }
  read_wind(rd, root, doc);
  if (const CPLJSONObject d = root.GetObj("detection"); d.IsValid() && d.GetType() == CPLJSONObject::Type::Object) {
    // ---- detection members
    doc.detection.model = rd.text(d, "model", "collection: detection");
    if (doc.detection.model != "pod" && doc.detection.model != "sweep_width")
      rd.bad("collection: detection: model '" + doc.detection.model + "' is not pod or sweep_width");
    doc.detection.pod = rd.number(d, "pod", "collection: detection", false, -1);
    doc.detection.sweep_width_m = rd.number(d, "sweep_width_m", "collection: detection", false, -1);
    const CPLJSONObject by = d.GetObj("sweep_width_by_class");
    if (by.IsValid())
      for (const auto& c : by.GetChildren())
        doc.detection.sweep_width_by_class.emplace_back(c.GetName(), rd.number(by, c.GetName(), "collection: detection"));
    doc.detection.subject = rd.text(d, "subject", "collection: detection", false);
    if (doc.detection.subject.empty()) doc.detection.subject = "many";
    doc.expected_reward = rd.number(root, "expected_reward", "collection", false, -1);
    doc.pos = rd.number(root, "pos", "collection", false, -1);
  }
  const CPLJSONArray zones = root.GetArray("no_fly");
  if (zones.IsValid()) {
    for (int z = 0; z < zones.Size(); ++z) {
      const std::string where = "no_fly[" + std::to_string(z) + "]";
      std::vector<std::vector<std::pair<double, double>>> polygon;
      const CPLJSONArray rings = zones[z].ToArray();
      if (!rings.IsValid()) rd.bad(where + ": not a list of rings");
      for (int r = 0; r < rings.Size(); ++r) {
        const CPLJSONArray pts = rings[r].ToArray();
        if (!pts.IsValid()) rd.bad(where + ": ring is not a list of positions");
        std::vector<std::pair<double, double>> ring;
        for (int i = 0; i < pts.Size(); ++i) ring.push_back(rd.position(pts[i].ToArray(), where));
        polygon.push_back(std::move(ring));
      }
      doc.no_fly.push_back(std::move(polygon));
    }
  }
}

// One route line (a UAV's sortie) and the positions of its line.
UavRoute read_route_line(const Reader& rd, const CPLJSONObject& props, const CPLJSONObject& geom,
                         const std::string& where, int uav, int sortie,
                         std::vector<std::pair<double, double>>& line) {
  UavRoute u;
  u.uav = uav;
  u.sortie = sortie;
  u.algorithm = rd.text(props, "algorithm", where, false);
  u.length_m = rd.number(props, "length_m", where);
  u.endurance_m = rd.number(props, "endurance_m", where, false);
  u.endurance_s = rd.number(props, "endurance_s", where, false);
  u.reserve_m = rd.number(props, "reserve_m", where, false);
  u.reserve_s = rd.number(props, "reserve_s", where, false);
  if (u.reserve_m < 0 || u.reserve_s < 0) rd.bad(where + ": a reserve must not be negative");
  u.site = rd.text(props, "site", where, false);
  u.farthest_m = rd.number(props, "farthest_m", where, false);
  u.layer_m = rd.number(props, "layer_m", where, false);
  u.start_s = rd.number(props, "start_s", where, false);
  if (u.start_s < 0) rd.bad(where + ": start_s must not be negative");
  u.reward = rd.number(props, "reward", where);
  u.covered_cells = rd.integer(props, "covered_cells", where);
  u.duration_s = rd.number(props, "duration_s", where);
  u.flight_time_s = rd.number(props, "flight_time_s", where, false, -1);
  u.worst_wind_from_deg = rd.number(props, "worst_wind_from_deg", where, false, -1);
  u.land_s = rd.number(props, "land_s", where, false, -1);
  u.hold_s = rd.number(props, "hold_s", where, false, -1);
  u.expected_reward = rd.number(props, "expected_reward", where, false, -1);
  u.pos = rd.number(props, "pos", where, false, -1);
  const CPLJSONArray coords = geom.GetArray("coordinates");
  if (!coords.IsValid()) rd.bad(where + ": the route line has no coordinates");
  for (int k = 0; k < coords.Size(); ++k) line.push_back(rd.position(coords[k].ToArray(), where));
  return u;
}

// One waypoint.
RoutePoint read_waypoint(const Reader& rd, const CPLJSONObject& props, const CPLJSONObject& geom,
                         const std::string& where, int uav, int sortie) {
  RoutePoint p;
  p.uav = uav;
  p.sortie = sortie;
  p.seq = rd.integer(props, "seq", where);
  p.row = rd.integer(props, "row", where);
  p.col = rd.integer(props, "col", where);
  p.kind = rd.text(props, "kind", where);
  if (p.kind != "launch" && p.kind != "cover" && p.kind != "transit")
    rd.bad(where + ": kind '" + p.kind + "' is not launch, cover or transit");
  p.reward = rd.number(props, "reward", where);
  p.cum_length_m = rd.number(props, "cum_length_m", where);
  p.eta_s = rd.number(props, "eta_s", where);
  p.ground_speed_mps = rd.number(props, "ground_speed_mps", where, false, -1);
  p.pod = rd.number(props, "pod", where, false, -1);
  p.pod_cum = rd.number(props, "pod_cum", where, false, -1);
  const auto ll = rd.position(geom.GetArray("coordinates"), where);
  p.lon = ll.first;
  p.lat = ll.second;
  return p;
}

using RouteKey = std::pair<int, int>;  // (uav, sortie); files before version 2 have no sortie: 1
std::string route_name(const RouteKey& k) {
  return "uav " + std::to_string(k.first) + (k.second > 1 ? " sortie " + std::to_string(k.second) : std::string());
}

// The routes in (uav, sortie) order, each with its waypoints in seq order, checked against
// its line; sets doc.uavs and doc.sorties.
void assemble_routes(const Reader& rd, std::map<RouteKey, UavRoute>& routes,
                     std::map<RouteKey, std::vector<RoutePoint>>& points,
                     std::map<RouteKey, std::vector<std::pair<double, double>>>& line_points, RoutesDocument& doc) {
  const auto& name = route_name;
  if (routes.empty()) rd.bad("no route (LineString feature) in the file");
  // UAV numbers are 1..n, or a subset after a re-plan in flight (plan --resume drops lost UAVs
  // and the others keep their numbers); each UAV's sorties are 1, 2, ...
  int expected_sortie = 1, previous_uav = 0;
  int max_sortie = 1;
  for (auto& [key, route] : routes) {
    const int uav = key.first;
    if (uav < 1) rd.bad("uav numbers must be 1 or more, found " + std::to_string(uav));
    if (uav != previous_uav) previous_uav = uav, expected_sortie = 1;
    if (key.second != expected_sortie)
      rd.bad("uav " + std::to_string(uav) + ": sortie numbers are not 1, 2, ... (sortie " +
             std::to_string(expected_sortie) + " is missing)");
    ++expected_sortie;
    max_sortie = std::max(max_sortie, key.second);
    auto& pts = points[key];
    std::stable_sort(pts.begin(), pts.end(),
                     [](const RoutePoint& a, const RoutePoint& b) { return a.seq < b.seq; });
    for (size_t k = 0; k < pts.size(); ++k)
      if (pts[k].seq != static_cast<int>(k))
        rd.bad(name(key) + ": waypoint seq " + std::to_string(k) +
               " is missing or repeated");
    if (pts.empty()) rd.bad(name(key) + ": no waypoints");
    // Exports are made from the waypoints; a line edited apart from them (in QGIS, say) would
    // show one route on the map and fly another.
    const auto& line = line_points[key];
    const bool single = pts.size() == 1 && line.size() == 2;  // zero-length line at the launch
    if (line.size() != pts.size() && !single)
      rd.bad(name(key) + ": the route line has " + std::to_string(line.size()) +
             " positions but there are " + std::to_string(pts.size()) + " waypoints");
    for (size_t k = 0; k < line.size(); ++k) {
      const RoutePoint& w = pts[single ? 0 : k];
      if (std::fabs(line[k].first - w.lon) > 1e-6 || std::fabs(line[k].second - w.lat) > 1e-6)
        rd.bad(name(key) + ": the route line's position " + std::to_string(k) +
               " is not at waypoint " + std::to_string(w.seq));
    }
    route.points = std::move(pts);
    doc.uavs.push_back(std::move(route));
  }
  for (const auto& [key, pts] : points)
    if (!routes.count(key)) rd.bad("waypoints for " + name(key) + " without a route line");
  doc.sorties = max_sortie;
}

}  // namespace

RoutesDocument read_routes_geojson(const std::string& path) {
  const DefaultStage stage("export");
  geo::init_gdal();
  const ScopedPath file(path);
  Reader rd;
  CPLJSONDocument json;
  load_routes_json(path, rd, json);
  const CPLJSONObject root = json.GetRoot();
  RoutesDocument doc;
  read_collection(rd, root, doc);

  const CPLJSONArray features = root.GetArray("features");
  if (!features.IsValid()) rd.bad("no 'features' array");
  std::map<RouteKey, UavRoute> routes;
  std::map<RouteKey, std::vector<RoutePoint>> points;
  std::map<RouteKey, std::vector<std::pair<double, double>>> line_points;
  for (int i = 0; i < features.Size(); ++i) {
    const std::string where = "feature " + std::to_string(i);
    const CPLJSONObject f = features[i];
    const CPLJSONObject props = f.GetObj("properties");
    const CPLJSONObject geom = f.GetObj("geometry");
    if (!props.IsValid() || props.GetType() != CPLJSONObject::Type::Object) rd.bad(where + ": no properties");
    if (!geom.IsValid() || geom.GetType() != CPLJSONObject::Type::Object) rd.bad(where + ": no geometry");
    const std::string gtype = geom.GetString("type");
    const int uav = rd.integer(props, "uav", where);
    if (uav < 1) rd.bad(where + ": 'uav' must be 1 or more");
    int sortie = 1;
    if (props.GetObj("sortie").IsValid() && props.GetObj("sortie").GetType() != CPLJSONObject::Type::Null) {
      sortie = rd.integer(props, "sortie", where);
      if (sortie < 1) rd.bad(where + ": 'sortie' must be 1 or more");
    }
    const RouteKey key{uav, sortie};
    if (gtype == "LineString") {
      if (routes.count(key)) rd.bad(where + ": a second route line for " + route_name(key));
      routes[key] = read_route_line(rd, props, geom, where, uav, sortie, line_points[key]);
    } else if (gtype == "Point") {
      points[key].push_back(read_waypoint(rd, props, geom, where, uav, sortie));
    } else {
      rd.bad(where + ": geometry type '" + gtype + "' (expected LineString or Point)");
    }
  }
  assemble_routes(rd, routes, points, line_points, doc);
  return doc;
}

}  // namespace heatcover::out
