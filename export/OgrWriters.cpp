// KML (LIBKML driver), GPX (GPX driver) and GeoPackage (GPKG driver) writers. GDAL's
// drivers do the XML/SQLite work; we decide the layers, fields and styles.
#include <cpl_conv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <ogr_featurestyle.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "export/Cells.hpp"
#include "export/Dem.hpp"
#include "export/Palette.hpp"
#include "export/QgisStyles.hpp"
#include "export/Writers.hpp"

#include "geo/Gdal.hpp"
#include "geo/StagedWrite.hpp"

namespace heatcover::out {

double waypoint_altitude_m(const RoutePoint& p, double altitude_m, const ExportOptions& options,
                           const DemSampler* dem) {
  return options.amsl && dem ? dem->elevation_m(p.lon, p.lat) + altitude_m : altitude_m;
}

namespace {

class VectorWriter {
 public:
  VectorWriter(const char* driver_name, const std::string& path, const std::string& target,
               const ExportOptions& options)
      : target_(target) {
    geo::init_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver_name);
    if (!drv) fail(ExitCode::Internal, target_, std::string("GDAL has no ") + driver_name + " driver");
    CPLStringList co;
    for (const auto& kv : options.creation_options) co.AddString(kv.c_str());
    for (const auto& kv : extra_dataset_options_) co.AddString(kv.c_str());
    geo::clear_gdal_error();
    staged_ = std::make_unique<geo::GdalStaging>(path, driver_name);
    ds_.reset(drv->Create(staged_->path().c_str(), 0, 0, 0, GDT_Unknown, co.List()));
    if (!ds_) fail(ExitCode::Output, target_, "cannot create: " + geo::last_gdal_error());
    srs_ = geo::wgs84();
  }
  GDALDataset* dataset() { return ds_.get(); }

  OGRLayer* layer(const std::string& name, OGRwkbGeometryType type,
                  const std::vector<std::string>& options = {}) {
    CPLStringList lco;
    for (const auto& kv : options) lco.AddString(kv.c_str());
    OGRLayer* l = ds_->CreateLayer(name.c_str(), &srs_, type, lco.List());
    if (!l) fail(ExitCode::Output, target_, "cannot create layer '" + name + "': " + geo::last_gdal_error());
    return l;
  }
  void field(OGRLayer* l, const char* name, OGRFieldType type) { geo::create_field(l, name, type, target_); }
  geo::FeaturePtr feature(OGRLayer* l) { return geo::FeaturePtr(OGRFeature::CreateFeature(l->GetLayerDefn())); }
  void add(OGRLayer* l, geo::FeaturePtr& f) {
    if (l->CreateFeature(f.get()) != OGRERR_NONE)
      fail(ExitCode::Output, target_, "cannot write a feature: " + geo::last_gdal_error());
  }
  void close() {
    geo::clear_gdal_error();
    ds_.reset();
    const std::string err = geo::last_gdal_error();
    if (!err.empty()) fail(ExitCode::Output, target_, "cannot finish writing: " + err);
    staged_->finish(target_);
  }

 private:
  std::string target_;
  std::vector<std::string> extra_dataset_options_;
  std::unique_ptr<geo::GdalStaging> staged_;  // declared before ds_: the dataset closes first
  geo::DatasetPtr ds_;
  OGRSpatialReference srs_;
};

std::string uav_name(int uav) { return "UAV " + std::to_string(uav); }

std::unique_ptr<OGRPolygon> polygon_from_ring(const std::vector<std::pair<double, double>>& ring) {
  auto poly = std::make_unique<OGRPolygon>();
  OGRLinearRing lr;
  for (const auto& [lon, lat] : ring) lr.addPoint(lon, lat);
  lr.closeRings();
  poly->addRing(&lr);
  return poly;
}

std::unique_ptr<OGRPolygon> polygon_from_ring(const std::array<std::pair<double, double>, 5>& ring) {
  return polygon_from_ring(std::vector<std::pair<double, double>>(ring.begin(), ring.end()));
}

// A no-fly zone (outer ring, then holes) as one polygon.
template <class Zone>
std::unique_ptr<OGRPolygon> zone_polygon(const Zone& zone) {
  auto poly = polygon_from_ring(zone.front());
  for (size_t i = 1; i < zone.size(); ++i) poly->addRing(polygon_from_ring(zone[i])->getExteriorRing());
  return poly;
}

// The fields every waypoint feature carries, in KML and in the GeoPackage.
void set_waypoint_fields(OGRFeature& f, const UavRoute& u, const RoutePoint& p, double hover_s) {
  f.SetField("uav", u.uav);
  f.SetField("seq", p.seq);
  f.SetField("row", p.row);
  f.SetField("col", p.col);
  f.SetField("kind", p.kind.c_str());
  f.SetField("reward", p.reward);
  f.SetField("cum_length_m", p.cum_length_m);
  f.SetField("eta_s", p.eta_s);
  f.SetField("hold_s", hold_time_s(p.kind, hover_s));
}

// Heat classes of the cells layer in KML (five bands of the heat scale).
int heat_band(double heat) { return std::min(4, static_cast<int>(std::floor(heat * 5))); }

// --sorties: OGR writes one flat KML folder per layer ("UAV 2 sortie 1", "UAV 2 sortie 2",
// ...); this wraps each UAV's sortie folders in a folder named after the UAV. A KMZ (zipped)
// keeps the flat folders.
// The writers work in /vsimem/ (write_through_vsimem): GDAL's virtual file API.
bool read_vsi_text(const std::string& path, std::string& text) {
  GByte* bytes = nullptr;
  vsi_l_offset size = 0;
  if (!VSIIngestFile(nullptr, path.c_str(), &bytes, &size, -1)) return false;
  text.assign(reinterpret_cast<const char*>(bytes), size_t(size));
  VSIFree(bytes);
  return true;
}

void write_vsi_text(const std::string& path, const std::string& text, const std::string& target) {
  VSILFILE* out = VSIFOpenL(path.c_str(), "wb");
  bool ok = out && VSIFWriteL(text.data(), 1, text.size(), out) == text.size();
  if (out && VSIFCloseL(out) != 0) ok = false;
  if (!ok) fail(ExitCode::Output, target, "cannot write (disk full or permission denied?)");
}

void nest_sortie_folders(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
                         const std::string& path, const std::string& target) {
  std::string text;
  if (!read_vsi_text(path, text) || text.compare(0, 5, "<?xml") != 0) return;
  std::vector<int> ids;
  for (const auto* u : uavs)
    if (std::find(ids.begin(), ids.end(), u->uav) == ids.end()) ids.push_back(u->uav);
  for (int id : ids) {
    const std::string name = uav_name(id);
    std::string slug = name;
    std::replace(slug.begin(), slug.end(), ' ', '_');
    int last = 0;
    for (const auto* u : uavs)
      if (u->uav == id) last = std::max(last, u->sortie);
    size_t first_at = std::string::npos, last_at = std::string::npos;
    for (int s = 1; s <= std::max(last, routes.sorties); ++s) {
      const size_t at = text.find("<Folder id=\"" + slug + "_sortie_" + std::to_string(s) + "\"");
      if (at == std::string::npos) continue;
      if (first_at == std::string::npos || at < first_at) first_at = at;
      if (last_at == std::string::npos || at > last_at) last_at = at;
    }
    if (first_at == std::string::npos) continue;
    const size_t end = text.find("</Folder>", last_at);
    if (end == std::string::npos) continue;
    text.insert(end + 9, "</Folder>");
    text.insert(first_at, "<Folder id=\"" + slug + "\"><name>" + name + "</name>");
  }
  write_vsi_text(path, text, target);
}

// GDAL's GPX writer names itself in <gpx creator="GDAL ...">; the file names heatcover.
void set_gpx_creator(const std::string& path, const std::string& target) {
  std::string text;
  if (!read_vsi_text(path, text)) return;
  const size_t gpx = text.find("<gpx ");
  const size_t close = text.find('>', gpx);
  const size_t at = text.find("creator=\"", gpx);
  if (gpx == std::string::npos || close == std::string::npos || at == std::string::npos || at > close) return;
  const size_t end = text.find('"', at + 9);
  if (end == std::string::npos || end > close) return;
  text.replace(at + 9, end - (at + 9), "heatcover " + version_string());
  write_vsi_text(path, text, target);
}

}  // namespace

void write_kml(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
               const std::string& path, const std::string& target, const ExportOptions& options,
               const DemSampler* dem) {
  ExportOptions o = options;
  o.creation_options.insert(o.creation_options.begin(), "NAME=heatcover routes (" + routes.algorithm + ")");
  // <atom:author><atom:name>: the program that wrote the file (KML has no creator attribute).
  o.creation_options.insert(o.creation_options.begin(), "AUTHOR_NAME=heatcover " + version_string());
  // ExtendedData as <Data name><value> instead of a Schema with SimpleData: GDAL 3.6's
  // LIBKML writer slows down with the square of the placemarks in SchemaData mode
  // (5000 waypoints: 9.9 s against 0.7 s; a 50-UAV mission of 240 000 waypoints did not
  // finish in hours). Google Earth and QGIS read both. Outlives the writer: the document is
  // serialised when it closes.
  CPLConfigOptionSetter untyped_data("LIBKML_USE_SIMPLEFIELD", "NO", false);
  VectorWriter w("LIBKML", path, target, o);
  const double altitude = effective_altitude_m(routes, options);
  const double hover = effective_hover_s(routes, options);
  const char* altitude_mode = options.amsl ? "absolute" : "relativeToGround";

  // Shared styles in the Document, referenced by styleUrl.
  OGRStyleTable styles;
  // No icon URL: field laptops are offline, so points keep the viewer's built-in marker,
  // coloured and scaled per UAV and kind (launch larger, transit half-transparent).
  for (const auto* u : uavs) {
    const std::string k = std::to_string(u->uav);
    const Rgb c = uav_colour(u->uav);
    styles.AddStyle(("route_uav" + k).c_str(), ("PEN(c:" + ogr_colour(c) + ",w:4px)").c_str());
    styles.AddStyle(("cover_uav" + k).c_str(),
                    ("SYMBOL(c:" + ogr_colour(c) + ",s:0.8)").c_str());
    styles.AddStyle(("transit_uav" + k).c_str(),
                    ("SYMBOL(c:" + ogr_colour(c, 128) + ",s:0.5)").c_str());
    styles.AddStyle(("launch_uav" + k).c_str(),
                    ("SYMBOL(c:" + ogr_colour(c) + ",s:1.2)").c_str());
  }
  styles.AddStyle("no_fly", "PEN(c:#FF0000FF,w:3px);BRUSH(fc:#FF000060)");
  for (int b = 0; b < 5; ++b)
    styles.AddStyle(("heat" + std::to_string(b)).c_str(),
                    ("PEN(c:#00000040,w:1px);BRUSH(fc:" + ogr_colour(heat_colour((b + 0.5) / 5), 150) + ")").c_str());
  w.dataset()->SetStyleTable(&styles);

  for (const auto* u : uavs) {
    const std::string k = std::to_string(u->uav);
    // --sorties: a folder per UAV and sortie, nested under the UAV's folder afterwards
    // (nest_sortie_folders: OGR writes one flat folder per layer).
    const std::string folder = uav_name(u->uav) + (routes.sorties > 1 ? " sortie " + std::to_string(u->sortie) : "");
    OGRLayer* l = w.layer(folder, wkbUnknown, {"FOLDER=YES"});
    w.field(l, "name", OFTString);
    w.field(l, "description", OFTString);
    w.field(l, "altitudeMode", OFTString);
    w.field(l, "uav", OFTInteger);
    if (routes.sorties > 1) w.field(l, "sortie", OFTInteger);
    w.field(l, "algorithm", OFTString);
    w.field(l, "length_m", OFTReal);
    w.field(l, "endurance_m", OFTReal);
    w.field(l, "covered_cells", OFTInteger);
    w.field(l, "duration_s", OFTReal);
    w.field(l, "seq", OFTInteger);
    w.field(l, "row", OFTInteger);
    w.field(l, "col", OFTInteger);
    w.field(l, "kind", OFTString);
    w.field(l, "reward", OFTReal);
    w.field(l, "cum_length_m", OFTReal);
    w.field(l, "eta_s", OFTReal);
    w.field(l, "hold_s", OFTReal);
    w.field(l, "altitude_m", OFTReal);

    auto route = w.feature(l);
    route->SetField("name", (folder + " route").c_str());
    if (routes.sorties > 1) route->SetField("sortie", u->sortie);
    char desc[256];
    std::snprintf(desc, sizeof desc, "%s: %.0f m, %d cells covered, reward %.1f, %.0f s", u->algorithm.c_str(),
                  u->length_m, u->covered_cells, u->reward, u->duration_s);
    route->SetField("description", desc);
    route->SetField("altitudeMode", altitude_mode);
    route->SetField("uav", u->uav);
    route->SetField("algorithm", u->algorithm.c_str());
    route->SetField("length_m", u->length_m);
    route->SetField("endurance_m", u->endurance_m);
    route->SetField("covered_cells", u->covered_cells);
    route->SetField("duration_s", u->duration_s);
    route->SetField("reward", u->reward);
    route->SetStyleString(("@route_uav" + k).c_str());
    OGRLineString line;
    for (const auto& p : u->points) line.addPoint(p.lon, p.lat, waypoint_altitude_m(p, altitude + u->layer_m, options, dem));
    if (line.getNumPoints() >= 2) route->SetGeometry(&line);  // a UAV that never left launch has no line
    w.add(l, route);

    for (const auto& p : u->points) {
      auto f = w.feature(l);
      f->SetField("name", (folder + " #" + std::to_string(p.seq) + " " + p.kind).c_str());
      if (routes.sorties > 1) f->SetField("sortie", u->sortie);
      f->SetField("altitudeMode", altitude_mode);
      set_waypoint_fields(*f, *u, p, hover);
      const double alt = waypoint_altitude_m(p, altitude + u->layer_m, options, dem);
      f->SetField("altitude_m", alt);
      f->SetStyleString(("@" + p.kind + "_uav" + k).c_str());
      OGRPoint pt(p.lon, p.lat, alt);
      f->SetGeometry(&pt);
      w.add(l, f);
    }
  }

  if (!routes.no_fly.empty()) {
    OGRLayer* l = w.layer("No-fly zones", wkbPolygon, {"FOLDER=YES"});
    w.field(l, "name", OFTString);
    int n = 1;
    for (const auto& zone : routes.no_fly) {
      if (zone.empty()) continue;
      auto f = w.feature(l);
      f->SetField("name", ("no-fly zone " + std::to_string(n++)).c_str());
      f->SetStyleString("@no_fly");
      auto poly = zone_polygon(zone);
      f->SetGeometry(poly.get());
      w.add(l, f);
    }
  }

  if (!options.heat_path.empty()) {
    geo::HeatReadOptions ro;
    const auto heat = geo::read_heat_raster(options.heat_path, ro);
    OGRLayer* l = w.layer("Covered cells", wkbPolygon, {"FOLDER=YES", "VISIBILITY=1"});
    w.field(l, "name", OFTString);
    w.field(l, "altitudeMode", OFTString);
    w.field(l, "row", OFTInteger);
    w.field(l, "col", OFTInteger);
    w.field(l, "heat", OFTReal);
    w.field(l, "reward", OFTReal);
    w.field(l, "class", OFTString);
    w.field(l, "covered_by", OFTInteger);
    for (const auto& c : cells_from_heat(heat, routes, true)) {
      auto f = w.feature(l);
      f->SetField("name", ("cell " + std::to_string(c.row) + "," + std::to_string(c.col)).c_str());
      f->SetField("altitudeMode", "clampToGround");
      f->SetField("row", c.row);
      f->SetField("col", c.col);
      f->SetField("heat", c.heat);
      f->SetField("reward", c.reward);
      if (!c.class_name.empty()) f->SetField("class", c.class_name.c_str());
      f->SetField("covered_by", c.covered_by);
      f->SetStyleString(("@heat" + std::to_string(heat_band(c.heat))).c_str());
      auto poly = polygon_from_ring(c.ring);
      f->SetGeometry(poly.get());
      w.add(l, f);
    }
  }
  w.close();
  if (routes.sorties > 1) nest_sortie_folders(routes, uavs, path, target);
}

void write_gpx(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
               const std::string& path, const std::string& target, const ExportOptions& options,
               const DemSampler* dem) {
  ExportOptions o = options;
  // Our per-waypoint properties go in <extensions> under our own namespace (GPX 1.1
  // allows any foreign namespace there; validators accept it).
  for (const char* kv : {"GPX_USE_EXTENSIONS=YES", "GPX_EXTENSIONS_NS=heatcover",
                         "GPX_EXTENSIONS_NS_URL=urn:heatcover:gpx:1"})
    o.creation_options.push_back(kv);
  VectorWriter w("GPX", path, target, o);
  const double altitude = effective_altitude_m(routes, options);
  const double hover = effective_hover_s(routes, options);
  // One <rte> per UAV: route_points features grouped by route_fid.
  OGRLayer* l = w.layer("route_points", wkbPoint);
  for (const char* name : {"uav", "seq", "row", "col"}) w.field(l, name, OFTInteger);
  for (const char* name : {"reward", "cum_length_m", "eta_s", "hold_s", "altitude_m"}) w.field(l, name, OFTReal);
  for (const auto* u : uavs) {
    for (const auto& p : u->points) {
      auto f = w.feature(l);
      f->SetField("route_fid", u->uav);
      f->SetField("route_name", uav_name(u->uav).c_str());
      f->SetField("name", (uav_name(u->uav) + " #" + std::to_string(p.seq)).c_str());
      f->SetField("type", p.kind.c_str());
      const double alt = waypoint_altitude_m(p, altitude + u->layer_m, options, dem);
      // <ele> is an elevation above sea level: written only when the altitude is AMSL.
      if (options.amsl) f->SetField("ele", alt);
      f->SetField("uav", u->uav);
      f->SetField("seq", p.seq);
      f->SetField("row", p.row);
      f->SetField("col", p.col);
      f->SetField("reward", p.reward);
      f->SetField("cum_length_m", p.cum_length_m);
      f->SetField("eta_s", p.eta_s);
      f->SetField("hold_s", hold_time_s(p.kind, hover));
      f->SetField("altitude_m", alt);
      OGRPoint pt(p.lon, p.lat);
      f->SetGeometry(&pt);
      w.add(l, f);
    }
  }
  w.close();
  set_gpx_creator(path, target);
}

void write_gpkg(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
                const std::string& path, const std::string& target, const ExportOptions& options,
                const DemSampler* dem) {
  VectorWriter w("GPKG", path, target, options);
  const double altitude = effective_altitude_m(routes, options);
  const double hover = effective_hover_s(routes, options);
  w.dataset()->StartTransaction();

  OGRLayer* rl = w.layer("routes", wkbLineString);
  w.field(rl, "uav", OFTInteger);
  w.field(rl, "sortie", OFTInteger);
  w.field(rl, "algorithm", OFTString);
  for (const char* name : {"length_m", "endurance_m", "endurance_s", "reward"}) w.field(rl, name, OFTReal);
  w.field(rl, "covered_cells", OFTInteger);
  w.field(rl, "duration_s", OFTReal);
  for (const auto* u : uavs) {
    auto f = w.feature(rl);
    f->SetField("uav", u->uav);
    f->SetField("sortie", u->sortie);
    f->SetField("algorithm", u->algorithm.c_str());
    f->SetField("length_m", u->length_m);
    f->SetField("endurance_m", u->endurance_m);
    f->SetField("endurance_s", u->endurance_s);
    f->SetField("reward", u->reward);
    f->SetField("covered_cells", u->covered_cells);
    f->SetField("duration_s", u->duration_s);
    OGRLineString line;
    for (const auto& p : u->points) line.addPoint(p.lon, p.lat);
    if (line.getNumPoints() >= 2) f->SetGeometry(&line);
    w.add(rl, f);
  }

  OGRLayer* pl = w.layer("waypoints", wkbPoint);
  for (const char* name : {"uav", "sortie", "seq", "row", "col"}) w.field(pl, name, OFTInteger);
  w.field(pl, "kind", OFTString);
  for (const char* name : {"reward", "cum_length_m", "eta_s", "hold_s", "altitude_m"}) w.field(pl, name, OFTReal);
  for (const auto* u : uavs)
    for (const auto& p : u->points) {
      auto f = w.feature(pl);
      set_waypoint_fields(*f, *u, p, hover);
      f->SetField("sortie", u->sortie);
      f->SetField("altitude_m", waypoint_altitude_m(p, altitude + u->layer_m, options, dem));
      OGRPoint pt(p.lon, p.lat);
      f->SetGeometry(&pt);
      w.add(pl, f);
    }

  if (!routes.no_fly.empty()) {
    OGRLayer* l = w.layer("no_fly", wkbPolygon);
    w.field(l, "zone", OFTInteger);
    int n = 1;
    for (const auto& zone : routes.no_fly) {
      if (zone.empty()) continue;
      auto f = w.feature(l);
      f->SetField("zone", n++);
      auto poly = zone_polygon(zone);
      f->SetGeometry(poly.get());
      w.add(l, f);
    }
  }

  if (!options.heat_path.empty()) {
    geo::HeatReadOptions ro;
    const auto heat = geo::read_heat_raster(options.heat_path, ro);
    OGRLayer* l = w.layer("cells", wkbPolygon);
    w.field(l, "row", OFTInteger);
    w.field(l, "col", OFTInteger);
    w.field(l, "heat", OFTReal);
    w.field(l, "reward", OFTReal);
    w.field(l, "class", OFTString);
    w.field(l, "covered_by", OFTInteger);
    for (const auto& c : cells_from_heat(heat, routes, false)) {
      auto f = w.feature(l);
      f->SetField("row", c.row);
      f->SetField("col", c.col);
      f->SetField("heat", c.heat);
      f->SetField("reward", c.reward);
      if (!c.class_name.empty()) f->SetField("class", c.class_name.c_str());
      if (c.covered_by) f->SetField("covered_by", c.covered_by);
      auto poly = polygon_from_ring(c.ring);
      f->SetGeometry(poly.get());
      w.add(l, f);
    }
  }
  // QGIS default styles (export/QgisStyles.hpp), in the same transaction.
  std::vector<int> uav_numbers;
  for (const auto* u : uavs) uav_numbers.push_back(u->uav);
  add_layer_styles(w.dataset(), export_gpkg_styles(uav_numbers, !routes.no_fly.empty(), !options.heat_path.empty()), target);
  if (w.dataset()->CommitTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, target, "cannot commit: " + geo::last_gdal_error());
  w.close();
}

}  // namespace heatcover::out
