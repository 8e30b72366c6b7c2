#include "geo/MissionVectors.hpp"

#include <cpl_string.h>
#include <gdal_alg.h>

#include <cerrno>
#include <cstdlib>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"

namespace heatcover::geo {
namespace {

struct GeometryDeleter {
  void operator()(OGRGeometry* g) const noexcept { OGRGeometryFactory::destroyGeometry(g); }
};
using GeometryPtr = std::unique_ptr<OGRGeometry, GeometryDeleter>;

OGRSpatialReference layer_srs(OGRLayer* layer) {
  const OGRSpatialReference* s = layer->GetSpatialRef();
  OGRSpatialReference srs = s ? *s : wgs84();
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

// Polygons of g (a polygon, a multipolygon or a collection holding them).
void collect_polygons(const OGRGeometry* g, std::vector<GeometryPtr>& out) {
  if (!g) return;
  const auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPolygon || t == wkbCurvePolygon) {
    out.emplace_back(g->clone());
  } else if (t == wkbMultiPolygon || t == wkbGeometryCollection || t == wkbMultiSurface) {
    for (const OGRGeometry* part : *g->toGeometryCollection()) collect_polygons(part, out);
  }
}

}  // namespace

NoFlyZones read_no_fly(const std::string& path, const CellGrid& grid) {
  init_gdal();
  DatasetPtr ds = open_vector(path);
  const OGRSpatialReference grid_srs = geo::grid_srs(grid, path);
  NoFlyZones z;
  std::vector<GeometryPtr> in_grid;
  for (OGRLayer* layer : ds->GetLayers()) {
    const OGRSpatialReference srs = layer_srs(layer);
    TransformPtr to_grid = make_transform(srs, grid_srs);
    TransformPtr to_wgs = make_transform(srs, wgs84());
    layer->ResetReading();
    for (auto& feature : *layer) {
      std::vector<GeometryPtr> polys;
      collect_polygons(feature->GetGeometryRef(), polys);
      for (auto& p : polys) {
        GeometryPtr wgs(p->clone());
        if (wgs->transform(to_wgs.get()) != OGRERR_NONE || p->transform(to_grid.get()) != OGRERR_NONE)
          fail(ExitCode::Crs, path, "cannot transform a no-fly polygon to the grid CRS");
        char* wkt = nullptr;
        wgs->exportToWkt(&wkt);
        z.wgs84_wkt.emplace_back(wkt ? wkt : "");
        CPLFree(wkt);
        in_grid.push_back(std::move(p));
      }
    }
  }
  if (in_grid.empty()) fail(ExitCode::Data, path, "no polygon found (no-fly zones must be polygons)");
  z.polygons = int(in_grid.size());

  // Burn onto an in-memory copy of the cell grid.
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  if (!mem) fail(ExitCode::Internal, path, "GDAL MEM driver not available");
  DatasetPtr raster(mem->Create("", grid.cols, grid.rows, 1, GDT_Byte, nullptr));
  if (!raster) fail(ExitCode::Internal, path, "cannot create the no-fly mask: " + last_gdal_error());
  auto gt = grid.geotransform();
  raster->SetGeoTransform(gt.data());
  raster->SetProjection(grid.crs_wkt.c_str());
  std::vector<OGRGeometryH> handles;
  for (auto& g : in_grid) handles.push_back(OGRGeometry::ToHandle(g.get()));
  int band = 1;
  std::vector<double> burn(handles.size(), 1.0);
  const CPLStringList opts = CPLStringList().SetNameValue("ALL_TOUCHED", "TRUE");
  const CPLErr err = GDALRasterizeGeometries(GDALDataset::ToHandle(raster.get()), 1, &band, int(handles.size()),
                                             handles.data(), nullptr, nullptr, burn.data(), opts.List(), nullptr,
                                             nullptr);
  if (err != CE_None) fail(ExitCode::Data, path, "cannot rasterise the no-fly zones: " + last_gdal_error());
  z.blocked.assign(size_t(grid.rows) * grid.cols, 0);
  if (raster->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, grid.cols, grid.rows, z.blocked.data(), grid.cols,
                                         grid.rows, GDT_Byte, 0, 0, nullptr) != CE_None)
    fail(ExitCode::Internal, path, "cannot read the no-fly mask: " + last_gdal_error());
  for (uint8_t b : z.blocked) z.blocked_cells += b != 0;
  return z;
}

std::vector<LaunchSite> read_launch_file(const std::string& path) {
  init_gdal();
  DatasetPtr ds = open_vector(path);
  if (ds->GetLayerCount() < 1) fail(ExitCode::Data, path, "no layer");
  OGRLayer* layer = ds->GetLayer(0);
  TransformPtr to_wgs = make_transform(layer_srs(layer), wgs84());
  const int uavs_field = layer->GetLayerDefn()->GetFieldIndex("uavs");
  const int name_field = layer->GetLayerDefn()->GetFieldIndex("name");
  std::vector<LaunchSite> sites;
  long total_uavs = 0;
  layer->ResetReading();
  for (auto& feature : *layer) {
    const OGRGeometry* g = feature->GetGeometryRef();
    if (!g) continue;
    if (wkbFlatten(g->getGeometryType()) != wkbPoint)
      fail(ExitCode::Data, path,
           "feature " + std::to_string(feature->GetFID()) + " is a " + g->getGeometryName() + ", launch sites must be points");
    const OGRPoint* p = g->toPoint();
    double x = p->getX(), y = p->getY();
    if (!to_wgs->Transform(1, &x, &y)) fail(ExitCode::Crs, path, "cannot transform a launch point to WGS84");
    LaunchSite s{x, y, 1, {}};
    if (name_field >= 0 && feature->IsFieldSetAndNotNull(name_field)) s.name = feature->GetFieldAsString(name_field);
    if (uavs_field >= 0 && feature->IsFieldSetAndNotNull(uavs_field)) {
      // Read as text and parse whole: "many", "2.5" or 1e8 are refused, not read as 0, 2 or
      // a hundred million UAVs.
      const std::string text = feature->GetFieldAsString(uavs_field);
      char* end = nullptr;
      errno = 0;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE || n < 1 || n > kMaxUavs)
        fail(ExitCode::Data, path,
             "feature " + std::to_string(feature->GetFID()) + ": field 'uavs' is '" + text +
                 "', expected a whole number from 1 to " + std::to_string(kMaxUavs));
      s.uavs = int(n);
    }
    total_uavs += s.uavs;
    if (total_uavs > kMaxUavs)
      fail(ExitCode::Data, path,
           "the launch sites' 'uavs' add up to more than " + std::to_string(kMaxUavs) + " UAVs");
    sites.push_back(s);
  }
  if (sites.empty()) fail(ExitCode::Data, path, "no launch point found");
  return sites;
}

std::vector<std::pair<double, double>> launch_points_per_uav(const std::vector<LaunchSite>& sites) {
  std::vector<std::pair<double, double>> out;
  for (const auto& s : sites)
    for (int i = 0; i < s.uavs; ++i) out.push_back({s.lon, s.lat});
  return out;
}


}  // namespace heatcover::geo
