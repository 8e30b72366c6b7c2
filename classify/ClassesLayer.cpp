#include "classify/ClassesLayer.hpp"

#include <cpl_string.h>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/GridCrs.hpp"
#include "geo/CellLayer.hpp"
#include "geo/Gdal.hpp"
#include "geo/StagedWrite.hpp"
#include "plan/HeatGraph.hpp"

namespace heatcover::classify {

std::string classes_driver_for(const std::string& path, const std::string& format) {
  const ScopedStage stage("classify");
  if (!format.empty()) {
    geo::init_gdal();
    if (!GetGDALDriverManager()->GetDriverByName(format.c_str()))
      fail(ExitCode::Usage, path, "unknown vector format '" + format + "'");
    return format;
  }
  if (path == "-") return "GeoJSON";
  const std::string ext = file_extension(path);
  if (ext == "gpkg") return "GPKG";
  if (ext == "geojson" || ext == "json") return "GeoJSON";
  if (ext == "shp") return "ESRI Shapefile";
  if (ext == "fgb") return "FlatGeobuf";
  if (ext == "sqlite") return "SQLite";
  fail(ExitCode::Usage, path,
       "cannot tell the vector format from the extension (use .gpkg, .geojson, .shp, .fgb)");
}

void write_cell_classes(const CellClasses& cells, const std::string& path, const ClassesLayerOptions& o) {
  const DefaultStage stage("classify");
  AtomicOutput out(path, o.overwrite);
  write_cell_classes_to(cells, out.temp_path(), path, o);
  out.commit();
}

void write_cell_classes_to(const CellClasses& cells, const std::string& temp_path,
                           const std::string& path, const ClassesLayerOptions& o) {
  const DefaultStage stage("classify");
  geo::init_gdal();
  const std::string driver_name = classes_driver_for(path, o.format);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name.c_str());
  if (!driver) fail(ExitCode::Output, path, "GDAL has no " + driver_name + " driver");
  const bool geojson = driver_name == "GeoJSON";

  geo::clear_gdal_error();
  geo::GdalStaging staged(temp_path, driver_name);
  geo::DatasetPtr ds(driver->Create(staged.path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) fail(ExitCode::Output, path, "cannot create: " + geo::last_gdal_error());
  OGRSpatialReference grid_srs = geo::grid_srs(cells.grid, path);
  OGRSpatialReference wgs = geo::wgs84();
  OGRSpatialReference* layer_srs = geojson ? &wgs : &grid_srs;
  geo::TransformPtr to_layer;
  if (geojson) to_layer = geo::make_transform(grid_srs, wgs);

  CPLStringList lco;
  for (const auto& kv : o.creation_options) lco.AddString(kv.c_str());
  if (geojson && !lco.FetchNameValue("RFC7946")) lco.SetNameValue("RFC7946", "YES");
  OGRLayer* layer = ds->CreateLayer(kClassesLayerName, layer_srs, wkbPolygon, lco.List());
  if (!layer) fail(ExitCode::Output, path, "cannot create the layer: " + geo::last_gdal_error());
  auto add_field = [&](const char* name, OGRFieldType type, OGRFieldSubType sub = OFSTNone) {
    geo::create_field(layer, name, type, path, sub);
  };
  add_field("row", OFTInteger);
  add_field("col", OFTInteger);
  add_field("class", OFTString);
  add_field("class_index", OFTInteger);
  add_field("heat", OFTReal);
  add_field("reward", OFTReal);
  add_field("labelled", OFTInteger, OFSTBoolean);
  add_field("valid_fraction", OFTReal);
  const bool with_confidence = cells.confidence.size() == cells.heat.size();
  if (with_confidence) add_field("confidence", OFTReal);

  const geo::CellGrid& g = cells.grid;
  const bool transaction = ds->StartTransaction() == OGRERR_NONE;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const size_t i = size_t(r) * g.cols + c;
      geo::FeaturePtr f(OGRFeature::CreateFeature(layer->GetLayerDefn()));
      f->SetField("row", r);
      f->SetField("col", c);
      const bool has = cells.heat[i] >= 0 && cells.class_index[i] < cells.class_names.size();
      if (has) {
        f->SetField("class", cells.class_names[cells.class_index[i]].c_str());
        f->SetField("class_index", int(cells.class_index[i]));
        f->SetField("heat", double(cells.heat[i]));
        f->SetField("reward", plan::reward_from_heat(cells.heat[i]));
      } else {
        f->SetFieldNull(f->GetFieldIndex("class"));
        f->SetFieldNull(f->GetFieldIndex("class_index"));
        f->SetFieldNull(f->GetFieldIndex("heat"));
        f->SetFieldNull(f->GetFieldIndex("reward"));
      }
      f->SetField("labelled", cells.labelled.empty() ? 0 : int(cells.labelled[i]));
      f->SetField("valid_fraction", cells.valid_fraction.empty() ? 1.0 : double(cells.valid_fraction[i]));
      if (with_confidence) {
        if (cells.confidence[i] >= 0) f->SetField("confidence", double(cells.confidence[i]));
        else f->SetFieldNull(f->GetFieldIndex("confidence"));
      }
      const std::unique_ptr<OGRPolygon> poly = geo::cell_polygon(g, r, c);
      if (to_layer && poly->transform(to_layer.get()) != OGRERR_NONE)
        fail(ExitCode::Crs, path, "cannot transform the cells to WGS84");
      f->SetGeometry(poly.get());
      if (layer->CreateFeature(f.get()) != OGRERR_NONE)
        fail(ExitCode::Output, path, "cannot write a cell: " + geo::last_gdal_error());
    }
  }
  if (transaction && ds->CommitTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, path, "cannot commit: " + geo::last_gdal_error());
  ds.reset();
  staged.finish(path);
}

}  // namespace heatcover::classify
