#include "Vectors.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <filesystem>
#include <stdexcept>

#include "geo/Gdal.hpp"

namespace heatcover::test {

OGRSpatialReference epsg(int code) {
  OGRSpatialReference s;
  if (s.importFromEPSG(code) != OGRERR_NONE) throw std::runtime_error("EPSG:" + std::to_string(code) + " unknown");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

void write_vector(const std::string& path, const VectorLayerSpec& spec, const std::vector<VectorFeature>& features) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": " + what + " (" + geo::last_gdal_error() + ")");
  };
  geo::init_gdal();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(spec.driver.c_str());
  if (!driver) fail("no OGR driver " + spec.driver);
  std::error_code ec;
  std::filesystem::remove(path, ec);
  geo::DatasetPtr ds(driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) fail("cannot create");
  OGRSpatialReference layer_srs = spec.srs;
  layer_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference from = spec.geometry_srs.IsEmpty() ? layer_srs : spec.geometry_srs;
  from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo::TransformPtr transform;
  if (!layer_srs.IsEmpty() && !from.IsSame(&layer_srs))
    transform.reset(OGRCreateCoordinateTransformation(&from, &layer_srs));
  CPLStringList options;
  for (const auto& kv : spec.layer_options) options.AddString(kv.c_str());
  if (spec.driver == "GeoJSON" && !options.FetchNameValue("RFC7946")) options.SetNameValue("RFC7946", "YES");
  OGRLayer* layer = ds->CreateLayer(spec.layer.c_str(), layer_srs.IsEmpty() ? nullptr : &layer_srs, spec.type,
                                    options.List());
  if (!layer) fail("cannot create layer " + spec.layer);
  for (const auto& [name, type] : spec.fields) {
    OGRFieldDefn field(name.c_str(), type);
    if (layer->CreateField(&field) != OGRERR_NONE) fail("cannot create field " + name);
  }
  for (const VectorFeature& f : features) {
    geo::FeaturePtr feature(OGRFeature::CreateFeature(layer->GetLayerDefn()));
    for (const auto& [name, value] : f.values) {
      if (feature->GetFieldIndex(name.c_str()) < 0) fail("no field " + name);
      feature->SetField(name.c_str(), value.c_str());
    }
    if (!f.wkt.empty()) {
      OGRGeometry* g = nullptr;
      if (OGRGeometryFactory::createFromWkt(f.wkt.c_str(), nullptr, &g) != OGRERR_NONE || !g) fail("bad WKT " + f.wkt);
      if (transform && g->transform(transform.get()) != OGRERR_NONE) {
        OGRGeometryFactory::destroyGeometry(g);
        fail("cannot transform " + f.wkt);
      }
      feature->SetGeometryDirectly(g);
    }
    if (layer->CreateFeature(feature.get()) != OGRERR_NONE) fail("cannot write a feature");
  }
  ds.reset();  // closes the file
}

VectorLayerSpec launch_sites_layer(const OGRSpatialReference& layer_srs, const OGRSpatialReference& geometry_srs) {
  VectorLayerSpec spec;
  spec.layer = "sites";
  spec.srs = layer_srs;
  spec.geometry_srs = geometry_srs;
  spec.type = wkbPoint;
  spec.fields = {{"uavs", OFTInteger}};
  return spec;
}

std::string rectangle_wkt(double x0, double y0, double x1, double y1) {
  return CPLSPrintf("POLYGON ((%.3f %.3f,%.3f %.3f,%.3f %.3f,%.3f %.3f,%.3f %.3f))", x0, y0, x0, y1, x1, y1, x1, y0,
                    x0, y0);
}

}  // namespace heatcover::test
