#include "geo/GridCrs.hpp"
#include "geo/CellLayer.hpp"

#include <cpl_string.h>

#include <map>

#include "core/AtomicOutput.hpp"
#include "geo/StagedWrite.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::geo {

std::unique_ptr<OGRPolygon> cell_polygon(const CellGrid& grid, int row, int col) {
  const XY tl = grid.top_left(row, col);
  const double s = grid.cell_size_m;
  OGRLinearRing ring;
  ring.addPoint(tl.x, tl.y);
  ring.addPoint(tl.x, tl.y - s);
  ring.addPoint(tl.x + s, tl.y - s);
  ring.addPoint(tl.x + s, tl.y);
  ring.addPoint(tl.x, tl.y);
  auto poly = std::make_unique<OGRPolygon>();
  poly->addRing(&ring);
  return poly;
}
namespace {

const std::map<std::string, std::string>& drivers_by_extension() {
  static const std::map<std::string, std::string> m = {
      {"gpkg", "GPKG"},       {"geojson", "GeoJSON"},        {"json", "GeoJSON"},
      {"fgb", "FlatGeobuf"},  {"shp", "ESRI Shapefile"},     {"sqlite", "SQLite"},
      {"csv", "CSV"},         {"geojsonl", "GeoJSONSeq"},    {"geojsons", "GeoJSONSeq"},
      {"kml", "KML"},         {"gml", "GML"}};
  return m;
}

bool driver_is_wgs84_only(const std::string& d) {
  return d == "GeoJSON" || d == "GeoJSONSeq" || d == "KML";
}

}  // namespace

std::string cell_layer_driver(const std::string& path, const std::string& format) {
  const DefaultStage stage("tile");
  init_gdal();
  std::string name;
  if (!format.empty()) {
    auto it = drivers_by_extension().find(CPLString(format).tolower());
    name = it != drivers_by_extension().end() ? it->second : format;
  } else if (path == "-") {
    name = "GeoJSON";
  } else {
    const std::string ext = file_extension(path);
    auto it = drivers_by_extension().find(ext);
    if (it == drivers_by_extension().end())
      fail(ExitCode::Usage, path,
           "cannot tell the output format from the extension '" + ext +
               "' (use .gpkg or .geojson, or -of DRIVER)");
    name = it->second;
  }
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(name.c_str());
  if (!drv || !drv->GetMetadataItem(GDAL_DCAP_VECTOR) || !drv->GetMetadataItem(GDAL_DCAP_CREATE))
    fail(ExitCode::Usage, path, "'" + name + "' is not a vector format GDAL can write");
  if (path == "-" && name != "GeoJSON" && name != "GeoJSONSeq")
    fail(ExitCode::Usage, path, "only GeoJSON can be written to stdout, not " + name);
  return name;
}

struct CellLayerWriter::Impl {
  CellLayerOptions options;
  CellGrid grid;
  std::vector<CellFieldDef> extra;
  std::string driver;
  bool wgs84_out = false;
  AtomicOutput out;
  std::unique_ptr<GdalStaging> staged;  // before ds: the dataset closes into it first
  DatasetPtr ds;
  OGRLayer* layer = nullptr;
  OGRSpatialReference grid_srs, ll;
  TransformPtr to_ll;
  int base_fields = 6;
  long long written = 0;
  bool in_transaction = false;
  bool index_on_commit = false;  // GeoPackage: R-tree built in commit(), not on close

  Impl(const CellLayerOptions& o, const CellGrid& g, std::vector<CellFieldDef> e, std::string drv)
      : options(o), grid(g), extra(std::move(e)), driver(std::move(drv)),
        out(o.path, o.overwrite) {}
};

CellLayerWriter::CellLayerWriter(const CellLayerOptions& options, const CellGrid& grid,
                                 std::vector<CellFieldDef> extra_fields) {
  const DefaultStage stage("tile");
  init_gdal();
  const std::string drv_name = cell_layer_driver(options.path, options.format);
  impl_ = std::make_unique<Impl>(options, grid, std::move(extra_fields), drv_name);
  Impl& m = *impl_;
  m.wgs84_out = driver_is_wgs84_only(drv_name);
  m.grid_srs = geo::grid_srs(grid, options.path);
  m.ll = wgs84();
  m.to_ll = make_transform(m.grid_srs, m.ll);

  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(drv_name.c_str());
  clear_gdal_error();
  // A GeoPackage of up to half a million cells (about 150 MB) is made in memory first.
  m.staged = std::make_unique<GdalStaging>(m.out.temp_path(), drv_name, grid.cell_count() > 500000);
  m.ds.reset(drv->Create(m.staged->path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!m.ds)
    fail(ExitCode::Output, options.path, "cannot create the output (" + last_gdal_error() + ")");
  CPLStringList lco;
  if (drv_name == "GeoJSON") {
    lco.SetNameValue("RFC7946", "YES");
    // 6 decimals (about 0.1 m): far below a cell, and what GeoJSON linters ask for.
    lco.SetNameValue("COORDINATE_PRECISION", "6");
  }
  for (const auto& kv : options.creation_options) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      fail(ExitCode::Usage, options.path, "-co expects NAME=VALUE, got '" + kv + "'");
    lco.SetNameValue(kv.substr(0, eq).c_str(), kv.substr(eq + 1).c_str());
  }
  // GDAL builds a GeoPackage's R-tree when the file is closed, also when it is about to be
  // removed: Ctrl-C on a grid of millions of cells then waited many seconds. The index is
  // built in commit() instead, so an abandoned file closes at once.
  if (drv_name == "GPKG" && !lco.FetchNameValue("SPATIAL_INDEX")) {
    lco.SetNameValue("SPATIAL_INDEX", "NO");
    m.index_on_commit = true;
  }
  OGRSpatialReference* layer_srs = m.wgs84_out ? &m.ll : &m.grid_srs;
  clear_gdal_error();
  m.layer = m.ds->CreateLayer(options.layer_name.c_str(), layer_srs, wkbPolygon, lco.List());
  if (!m.layer)
    fail(ExitCode::Output, options.path, "cannot create the layer (" + last_gdal_error() + ")");
  auto add_field = [&](const std::string& name, OGRFieldType t) { create_field(m.layer, name, t, options.path); };
  add_field("row", OFTInteger);
  add_field("col", OFTInteger);
  add_field("center_x", OFTReal);
  add_field("center_y", OFTReal);
  add_field("lon", OFTReal);
  add_field("lat", OFTReal);
  for (const auto& f : m.extra)
    add_field(f.name, f.type == CellFieldDef::Type::Integer ? OFTInteger64
                      : f.type == CellFieldDef::Type::Real  ? OFTReal
                                                            : OFTString);
  if (m.ds->TestCapability(ODsCTransactions) && m.ds->StartTransaction() == OGRERR_NONE)
    m.in_transaction = true;
}

CellLayerWriter::~CellLayerWriter() {
  // Not committed (an error or Ctrl-C): roll back first, so that closing the dataset does
  // not finish the pending rows of a file that is about to be removed.
  if (impl_ && impl_->ds && impl_->in_transaction) impl_->ds->RollbackTransaction();
}

const std::string& CellLayerWriter::driver() const { return impl_->driver; }
bool CellLayerWriter::is_wgs84() const { return impl_->wgs84_out; }
long long CellLayerWriter::cells_written() const { return impl_->written; }

void CellLayerWriter::write_cell(int row, int col, const std::vector<CellValue>& extra) {
  const DefaultStage stage("tile");
  Impl& m = *impl_;
  if (extra.size() != m.extra.size())
    fail(ExitCode::Internal, m.options.path, "wrong number of cell fields");
  const double s = m.grid.cell_size_m;
  const XY tl = m.grid.top_left(row, col);
  const XY c = m.grid.center(row, col);
  // Ring: top-left, bottom-left, bottom-right, top-right, closed (counter-clockwise, as
  // RFC 7946 asks for exterior rings).
  double xs[6] = {tl.x, tl.x, tl.x + s, tl.x + s, tl.x, c.x};
  double ys[6] = {tl.y, tl.y - s, tl.y - s, tl.y, tl.y, c.y};
  double lx[6], ly[6];
  std::copy(xs, xs + 6, lx);
  std::copy(ys, ys + 6, ly);
  int ok[6] = {0, 0, 0, 0, 0, 0};
  if (!m.to_ll->Transform(6, lx, ly, nullptr, ok) || !(ok[0] && ok[1] && ok[2] && ok[3] && ok[4] && ok[5]))
    fail(ExitCode::Crs, m.options.path,
         "cannot transform cell " + std::to_string(row) + "," + std::to_string(col) + " to WGS84");
  FeaturePtr f(OGRFeature::CreateFeature(m.layer->GetLayerDefn()));
  f->SetField(0, row);
  f->SetField(1, col);
  f->SetField(2, c.x);
  f->SetField(3, c.y);
  f->SetField(4, lx[5]);
  f->SetField(5, ly[5]);
  for (size_t i = 0; i < extra.size(); ++i) {
    const int idx = m.base_fields + static_cast<int>(i);
    const CellValue& v = extra[i];
    if (std::holds_alternative<std::monostate>(v))
      f->SetFieldNull(idx);
    else if (auto p = std::get_if<long long>(&v))
      f->SetField(idx, static_cast<GIntBig>(*p));
    else if (auto d = std::get_if<double>(&v))
      f->SetField(idx, *d);
    else
      f->SetField(idx, std::get<std::string>(v).c_str());
  }
  OGRLinearRing ring;
  const double* rx = m.wgs84_out ? lx : xs;
  const double* ry = m.wgs84_out ? ly : ys;
  for (int i = 0; i < 5; ++i) ring.addPoint(rx[i], ry[i]);
  OGRPolygon poly;
  poly.addRing(&ring);
  f->SetGeometry(&poly);
  if (m.layer->CreateFeature(f.get()) != OGRERR_NONE)
    fail(ExitCode::Output, m.options.path, "cannot write a cell (" + last_gdal_error() + ")");
  ++m.written;
  // Keep transactions bounded so the GeoPackage journal stays small.
  if (m.in_transaction && m.written % 100000 == 0) {
    m.ds->CommitTransaction();
    m.ds->StartTransaction();
  }
}

void CellLayerWriter::commit() {
  const DefaultStage stage("tile");
  Impl& m = *impl_;
  if (m.in_transaction && m.ds->CommitTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, m.options.path, "cannot commit the cells (" + last_gdal_error() + ")");
  m.in_transaction = false;
  if (m.index_on_commit) {
    clear_gdal_error();
    const std::string sql = "SELECT CreateSpatialIndex('" + std::string(m.layer->GetName()) + "', '" +
                            m.layer->GetGeometryColumn() + "')";
    m.ds->ReleaseResultSet(m.ds->ExecuteSQL(sql.c_str(), nullptr, nullptr));
    if (!last_gdal_error().empty())
      fail(ExitCode::Output, m.options.path, "cannot index the cells (" + last_gdal_error() + ")");
  }
  clear_gdal_error();
  GDALDataset* raw = m.ds.release();
  GDALClose(GDALDataset::ToHandle(raw));
  if (!last_gdal_error().empty())
    fail(ExitCode::Output, m.options.path, "cannot finish the output (" + last_gdal_error() + ")");
  m.staged->finish(m.options.path);
  m.out.commit();
}

}  // namespace heatcover::geo
