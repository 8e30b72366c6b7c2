#include "pipeline/ResumePositions.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "geo/Gdal.hpp"
#include "pipeline/VectorInput.hpp"

namespace heatcover::pipeline {
namespace {

long whole(const std::string& text, long lo, long hi, bool& ok) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  ok = !t.empty() && *end == '\0' && errno != ERANGE && v >= lo && v <= hi;
  return v;
}

}  // namespace

UavPositions read_positions(const std::string& path) {
  const DefaultStage stage("plan");
  geo::DatasetPtr ds = open_vector_input(path);
  const ScopedPath file(path);  // what every error below is about
  if (ds->GetLayerCount() < 1) fail_here(ExitCode::Data, "no layer");
  OGRLayer* layer = ds->GetLayer(0);
  const OGRSpatialReference* ls = layer->GetSpatialRef();
  OGRSpatialReference srs = ls ? *ls : geo::wgs84();
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo::TransformPtr to_wgs = geo::make_transform(srs, geo::wgs84());
  OGRFeatureDefn* defn = layer->GetLayerDefn();
  const int f_uav = defn->GetFieldIndex("uav");
  const int f_left = defn->GetFieldIndex("endurance_left");
  const int f_sortie = defn->GetFieldIndex("sortie");
  const int f_mission = defn->GetFieldIndex("mission");
  const int f_time = defn->GetFieldIndex("time_s");
  if (f_uav < 0) fail_here(ExitCode::Data, "no field 'uav' (the 1-based UAV number of each position)");
  UavPositions out;
  layer->ResetReading();
  for (auto& f : *layer) {
    const std::string where = "feature " + std::to_string(f->GetFID());
    const OGRGeometry* g = f->GetGeometryRef();
    if (!g || g->IsEmpty()) fail_here(ExitCode::Data, where + ": no position (a CSV needs lon and lat columns)");
    if (wkbFlatten(g->getGeometryType()) != wkbPoint)
      fail_here(ExitCode::Data, where + " is a " + std::string(g->getGeometryName()) + ", positions must be points");
    UavPosition p;
    double x = g->toPoint()->getX(), y = g->toPoint()->getY();
    if (!std::isfinite(x) || !std::isfinite(y) || !to_wgs->Transform(1, &x, &y))
      fail_here(ExitCode::Crs, where + ": cannot transform the position to WGS84");
    p.lon = x, p.lat = y;
    if (!f->IsFieldSetAndNotNull(f_uav)) fail_here(ExitCode::Data, where + ": field 'uav' is empty");
    bool ok = false;
    p.uav = int(whole(f->GetFieldAsString(f_uav), 1, 1000000, ok));
    if (!ok)
      fail_here(ExitCode::Data,
           where + ": field 'uav' is '" + f->GetFieldAsString(f_uav) + "', expected a UAV number (1, 2, ...)");
    for (const auto& q : out.uavs)
      if (q.uav == p.uav) fail_here(ExitCode::Data, where + ": uav " + std::to_string(p.uav) + " is listed twice");
    if (f_left >= 0 && f->IsFieldSetAndNotNull(f_left) && !trim(f->GetFieldAsString(f_left)).empty()) {
      const std::string t = f->GetFieldAsString(f_left);
      try {
        p.endurance_left = parse_budget(t, "endurance_left");
      } catch (const Error& e) {
        fail_here(ExitCode::Data, where + ": " + e.message());
      }
      if (!(p.endurance_left->value > 0))
        fail_here(ExitCode::Data, where + ": endurance_left '" + t + "' must be positive");
    }
    if (f_sortie >= 0 && f->IsFieldSetAndNotNull(f_sortie) && !trim(f->GetFieldAsString(f_sortie)).empty()) {
      p.sortie = int(whole(f->GetFieldAsString(f_sortie), 1, 1000, ok));
      if (!ok)
        fail_here(ExitCode::Data,
             where + ": field 'sortie' is '" + f->GetFieldAsString(f_sortie) + "', expected a sortie number (1, 2, ...)");
    }
    if (f_mission >= 0 && f->IsFieldSetAndNotNull(f_mission)) {
      const long m = whole(f->GetFieldAsString(f_mission), 1, 1L << 40, ok);
      if (ok) out.mission = m;
    }
    if (f_time >= 0 && f->IsFieldSetAndNotNull(f_time)) {
      const double t = f->GetFieldAsDouble(f_time);
      if (std::isfinite(t) && t >= 0) out.time_s = t;
    }
    out.uavs.push_back(p);
  }
  if (out.uavs.empty()) fail_here(ExitCode::Data, "no position found");
  return out;
}

}  // namespace heatcover::pipeline
