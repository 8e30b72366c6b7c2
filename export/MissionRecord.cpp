// The mission record is written through GDAL's GeoPackage driver (so that the file is a
// GeoPackage QGIS opens, with spatial indexes kept up to date by GDAL's triggers) inside
// one SQLite transaction per mission, and read with the SQLite C API.
#include "export/MissionRecord.hpp"
#include "export/RecordDetection.hpp"
#include "export/QgisStyles.hpp"

#include <cpl_conv.h>
#include <cpl_json.h>
#include <cpl_string.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <unistd.h>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "core/Version.hpp"
#include "export/JsonText.hpp"
#include "export/RecordLock.hpp"
#include "export/Sha256.hpp"
#include "export/Sqlite.hpp"
#include "geo/Gdal.hpp"

namespace fs = std::filesystem;

namespace heatcover::out {
namespace {

const char* const kGpkgOnly[] = {"GPKG", nullptr};

class RecordWriter {
 public:
  RecordWriter(GDALDataset* ds, std::string path)
      : ds_(ds), path_(std::move(path)) {}
  [[noreturn]] void fail_output(const std::string& what) const {
    fail(ExitCode::Output, path_, what + ": " + geo::last_gdal_error());
  }
  OGRLayer* layer(const char* name) const {
    OGRLayer* l = ds_->GetLayerByName(name);
    if (!l) fail(ExitCode::Data, path_, std::string("not a heatcover mission record (no '") + name + "' table)");
    return l;
  }
  void field(OGRLayer* l, const char* name, OGRFieldType type) const { geo::create_field(l, name, type, path_); }
  void sql(const std::string& statement) const {
    geo::clear_gdal_error();
    OGRLayer* r = ds_->ExecuteSQL(statement.c_str(), nullptr, nullptr);
    if (r) ds_->ReleaseResultSet(r);
    if (!geo::last_gdal_error().empty()) fail_output("SQL failed (" + statement.substr(0, 40) + "...)");
  }
  geo::FeaturePtr feature(OGRLayer* l) const { return geo::FeaturePtr(OGRFeature::CreateFeature(l->GetLayerDefn())); }
  void add(OGRLayer* l, geo::FeaturePtr& f) const {
    if (l->CreateFeature(f.get()) != OGRERR_NONE) fail_output(std::string("cannot insert into ") + l->GetName());
  }

 private:
  GDALDataset* ds_;
  std::string path_;
};

// A new, empty record, created under a temporary name and renamed into place.
void create_record(const std::string& path) {
  AtomicOutput out(path, false);
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (!drv) fail(ExitCode::Internal, path, "GDAL has no GPKG driver");
  {
    geo::clear_gdal_error();
    geo::DatasetPtr ds(drv->Create(out.temp_path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) fail(ExitCode::Output, path, "cannot create the mission record: " + geo::last_gdal_error());
    RecordWriter w(ds.get(), path);
    OGRSpatialReference wgs = geo::wgs84();
    auto make = [&](const char* name, OGRwkbGeometryType type, const char* identifier) {
      CPLStringList lco;
      lco.SetNameValue("FID", std::string(name) == "mission" ? "id" : "fid");
      lco.SetNameValue("IDENTIFIER", identifier);
      if (type != wkbNone) lco.SetNameValue("GEOMETRY_NAME", "geom");
      OGRLayer* l = ds->CreateLayer(name, type == wkbNone ? nullptr : &wgs, type, lco.List());
      if (!l) w.fail_output(std::string("cannot create table ") + name);
      return l;
    };
    OGRLayer* m = make("mission", wkbNone, "heatcover missions");
    for (const char* f : {"created_utc", "heatcover_version", "command_line", "options_json", "inputs_json",
                          "grid_crs_wkt"})
      w.field(m, f, OFTString);
    w.field(m, "cell_size_m", OFTReal);
    w.field(m, "algorithm", OFTString);
    w.field(m, "uav_count", OFTInteger);
    for (const char* f : {"total_reward", "cover_rate", "total_length_m", "speed_mps", "hover_s", "altitude_m"})
      w.field(m, f, OFTReal);
    w.field(m, "cell_count", OFTInteger);
    w.field(m, "upper_bound", OFTReal);
    w.field(m, "resumes_mission", OFTInteger64);
    w.field(m, "resumes_at_s", OFTReal);

    OGRLayer* in = make("input", wkbNone, "mission inputs");
    w.field(in, "mission", OFTInteger64);
    w.field(in, "role", OFTString);
    w.field(in, "path", OFTString);
    w.field(in, "size_bytes", OFTInteger64);
    w.field(in, "sha256", OFTString);

    OGRLayer* u = make("uav", wkbLineString, "mission routes (one per UAV)");
    w.field(u, "mission", OFTInteger64);
    w.field(u, "uav", OFTInteger);
    w.field(u, "sortie", OFTInteger);
    for (const char* f : {"launch_lon", "launch_lat", "endurance_m", "endurance_s", "length_m", "duration_s", "reward"})
      w.field(u, f, OFTReal);
    w.field(u, "covered_cells", OFTInteger);
    w.field(u, "algorithm", OFTString);

    OGRLayer* wp = make("waypoint", wkbPoint, "mission waypoints");
    w.field(wp, "mission", OFTInteger64);
    for (const char* f : {"uav", "sortie", "seq", "row", "col"}) w.field(wp, f, OFTInteger);
    for (const char* f : {"lon", "lat", "altitude_m"}) w.field(wp, f, OFTReal);
    w.field(wp, "kind", OFTString);
    for (const char* f : {"reward", "cum_length_m", "eta_s"}) w.field(wp, f, OFTReal);

    OGRLayer* c = make("cell", wkbPolygon, "mission cells");
    w.field(c, "mission", OFTInteger64);
    w.field(c, "row", OFTInteger);
    w.field(c, "col", OFTInteger);
    w.field(c, "heat", OFTReal);
    w.field(c, "reward", OFTReal);
    w.field(c, "class", OFTString);
    w.field(c, "covered_by", OFTInteger);
    // Closing the dataset runs GDAL's deferred table creation.
    geo::clear_gdal_error();
    ds.reset();
    if (!geo::last_gdal_error().empty())
      fail(ExitCode::Output, path, "cannot create the mission record: " + geo::last_gdal_error());
  }
  {
    geo::DatasetPtr ds(GDALDataset::Open(out.temp_path().c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, kGpkgOnly));
    if (!ds) fail(ExitCode::Output, path, "cannot reopen the new mission record: " + geo::last_gdal_error());
    RecordWriter w(ds.get(), path);
    w.sql("CREATE TABLE heatcover_meta (key TEXT PRIMARY KEY NOT NULL, value TEXT)");
    w.sql("INSERT INTO heatcover_meta (key, value) VALUES ('schema_version', '" +
          std::to_string(kMissionRecordSchemaVersion) + "')");
    for (const char* t : {"input", "uav", "waypoint", "cell"})
      w.sql(std::string("CREATE INDEX ") + t + "_mission_idx ON \"" + t + "\" (mission)");
    // QGIS default styles of the shared layers (any UAV number: colours from the data).
    add_layer_styles(ds.get(),
                     {{"uav", "geom", "heatcover routes", routes_qml({}), "heatcover: one colour per UAV", true},
                      {"waypoint", "geom", "heatcover waypoints", waypoints_qml(), "heatcover: waypoints by kind", true},
                      {"cell", "geom", "heatcover heat", cells_heat_qml(), "heatcover: cells by heat", true}},
                     path);
    ds.reset();
  }
  // Another process may have created the record meanwhile: its record is kept, and this
  // one's temporary goes (AtomicOutput's destructor); both then append to the same file.
  publish_new_record(out.temp_path(), path);
}

int schema_version_of(GDALDataset* ds) {
  geo::clear_gdal_error();
  OGRLayer* r = ds->ExecuteSQL("SELECT value FROM heatcover_meta WHERE key = 'schema_version'", nullptr, nullptr);
  if (!r) return -1;
  int v = -1;
  geo::FeaturePtr f(r->GetNextFeature());
  if (f) v = std::atoi(f->GetFieldAsString(0));
  ds->ReleaseResultSet(r);
  return v;
}

std::string json_array_text(const std::vector<std::string>& items) {
  CPLJSONArray a;
  for (const auto& s : items) a.Add(s);
  return json_text(a, false);
}

std::string inputs_json(const std::vector<RecordedInput>& inputs) {
  CPLJSONArray a;
  for (const auto& in : inputs) {
    CPLJSONObject o;
    o.Add("role", in.role);
    o.Add("path", in.path);
    o.Add("size_bytes", static_cast<GInt64>(in.size_bytes));
    o.Add("sha256", in.sha256);
    a.Add(o);
  }
  return json_text(a, false);
}

// Rolls the transaction back unless commit() was reached.
class Transaction {
 public:
  Transaction(GDALDataset* ds, const std::string& path) : ds_(ds) {
    if (ds_->StartTransaction(TRUE) != OGRERR_NONE)
      fail(ExitCode::Output, path, "cannot start a transaction: " + geo::last_gdal_error());
    take_record_write_lock(ds_, path);  // export/RecordLock.hpp: one writer at a time
  }
  ~Transaction() {
    if (!done_) ds_->RollbackTransaction();
  }
  bool commit() {
    done_ = true;
    return ds_->CommitTransaction() == OGRERR_NONE;
  }

 private:
  GDALDataset* ds_;
  bool done_ = false;
};

// QGIS lists every GeoPackage layer by name: for each mission, three views registered as
// feature layers ("mission 3 routes", "mission 3 waypoints", "mission 3 cells") over the
// shared tables, so a mission is one click away without writing a filter.
void add_mission_layers(const RecordWriter& w, GDALDataset* ds, long long id, const RoutesDocument& r, bool with_cells,
                        const std::string& path) {
  double min_x = 180, min_y = 90, max_x = -180, max_y = -90;
  for (const auto& u : r.uavs)
    for (const auto& p : u.points) {
      min_x = std::min(min_x, p.lon);
      max_x = std::max(max_x, p.lon);
      min_y = std::min(min_y, p.lat);
      max_y = std::max(max_y, p.lat);
    }
  const bool have_extent = min_x <= max_x;
  const std::string m = std::to_string(id);
  struct View {
    const char* suffix;
    const char* table;
    const char* columns;
    const char* geometry;
  };
  std::vector<View> views = {
      {"routes", "uav", "uav, sortie, launch_lon, launch_lat, endurance_m, endurance_s, length_m, duration_s, reward, "
                        "covered_cells, algorithm", "LINESTRING"},
      {"waypoints", "waypoint", "uav, sortie, seq, row, col, lon, lat, altitude_m, kind, reward, cum_length_m, eta_s",
       "POINT"}};
  if (with_cells) views.push_back({"cells", "cell", "row, col, heat, reward, class, covered_by", "POLYGON"});
  for (const auto& v : views) {
    const std::string name = "mission_" + m + "_" + v.suffix;
    w.sql("CREATE VIEW \"" + name + "\" AS SELECT fid, geom, mission, " + v.columns + " FROM \"" + v.table +
          "\" WHERE mission = " + m);
    char extent[160] = "NULL, NULL, NULL, NULL";
    if (have_extent) std::snprintf(extent, sizeof extent, "%.9f, %.9f, %.9f, %.9f", min_x, min_y, max_x, max_y);
    w.sql("INSERT INTO gpkg_contents (table_name, data_type, identifier, description, last_change, min_x, min_y, "
          "max_x, max_y, srs_id) VALUES ('" + name + "', 'features', 'mission " + m + " " + v.suffix + "', '" +
          v.suffix + " of mission " + m + "', strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), " + extent + ", 4326)");
    w.sql("INSERT INTO gpkg_geometry_columns (table_name, column_name, geometry_type_name, srs_id, z, m) VALUES ('" +
          name + "', 'geom', '" + v.geometry + "', 4326, 0, 0)");
  }
  // Their QGIS default styles (export/QgisStyles.hpp), in the mission's transaction; a record
  // made before heatcover wrote styles also gets the shared layers' styles.
  if (!ds->GetLayerByName("layer_styles")) {
    add_layer_styles(ds,
                     {{"uav", "geom", "heatcover routes", routes_qml({}), "heatcover: one colour per UAV", true},
                      {"waypoint", "geom", "heatcover waypoints", waypoints_qml(), "heatcover: waypoints by kind", true},
                      {"cell", "geom", "heatcover heat", cells_heat_qml(), "heatcover: cells by heat", true}},
                     path);
  }
  std::vector<int> uavs;
  for (const auto& u : r.uavs)
    if (std::find(uavs.begin(), uavs.end(), u.uav) == uavs.end()) uavs.push_back(u.uav);
  std::vector<LayerStyle> styles = {
      {"mission_" + m + "_routes", "geom", "heatcover routes", routes_qml(uavs), "heatcover: one colour per UAV", true},
      {"mission_" + m + "_waypoints", "geom", "heatcover waypoints", waypoints_qml(), "heatcover: waypoints by kind",
       true}};
  if (with_cells)
    styles.push_back({"mission_" + m + "_cells", "geom", "heatcover heat", cells_heat_qml(), "heatcover: cells by heat",
                      true});
  add_layer_styles(ds, styles, path);
}

}  // namespace

RecordedInput describe_input(const std::string& path, const std::string& role) {
  const DefaultStage stage("record");
  RecordedInput in;
  in.role = role;
  in.path = path;
  if (path == "-") return in;
  // A file read over the network (/vsicurl/, /vsis3/, an URL) is recorded with the size GDAL
  // reports and no SHA-256: hashing it would download all of it, which windowed reads avoid.
  if (geo::is_network_path(path) || path.rfind("/vsi", 0) == 0) {
    VSIStatBufL st;
    if (VSIStatL(geo::gdal_path_for(path).c_str(), &st) == 0) in.size_bytes = static_cast<long long>(st.st_size);
    return in;
  }
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) fail(ExitCode::Input, path, "cannot read its size: " + ec.message());
  in.size_bytes = static_cast<long long>(size);
  in.sha256 = sha256_file(path);
  return in;
}

namespace {

// Opens an existing record for update after the checks that give the user a reason
// (directory, read-only file or folder, lock, not a record, newer schema).
geo::DatasetPtr open_record_for_append(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail(ExitCode::Output, path, "is a directory, not a mission record");

  // SQLite writes the file and a journal beside it: say so instead of "not a record".
  if (::access(path.c_str(), W_OK) != 0)
    fail(ExitCode::Output, path, "is read-only; cannot add a mission (copy it or choose another --record)");
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (::access(folder.c_str(), W_OK) != 0)
    fail(ExitCode::Output, path, "its folder is read-only; SQLite cannot write its journal there");

  geo::clear_gdal_error();
  const RecordLockWait wait;  // GDAL's connection waits for a writer's commit too
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, kGpkgOnly));
  if (!ds && geo::last_gdal_error().find("locked") != std::string::npos)
    fail(ExitCode::Output, path, record_locked_message(path));
  if (!ds)
    fail(ExitCode::Data, path,
         "not a heatcover mission record (not a GeoPackage GDAL can update" +
             (geo::last_gdal_error().empty() ? std::string(")") : ": " + geo::last_gdal_error() + ")"));
  const int version = schema_version_of(ds.get());
  if (version < 0) fail(ExitCode::Data, path, "not a heatcover mission record (no heatcover_meta table)");
  if (version > kMissionRecordSchemaVersion)
    fail(ExitCode::Data, path,
         "mission record schema " + std::to_string(version) + " is newer than this heatcover (" +
             std::to_string(kMissionRecordSchemaVersion) + ")");
  return ds;
}

}  // namespace

void check_record_appendable(const std::string& path) {
  const DefaultStage stage("record");
  check_writable_target(path, true);  // a directory or device; a missing folder
  geo::init_gdal();
  std::error_code ec;
  if (!fs::exists(path, ec)) return;  // append_mission creates it
  open_record_for_append(path);
}

long long append_mission(const std::string& path, const MissionRecord& m, const MissionRecordOptions& /*options*/) {
  const DefaultStage stage("record");
  geo::init_gdal();
  std::error_code ec;
  if (!fs::exists(path, ec)) create_record(path);
  geo::DatasetPtr ds = open_record_for_append(path);
  RecordWriter w(ds.get(), path);
  OGRLayer* lm = w.layer("mission");
  OGRLayer* li = w.layer("input");
  OGRLayer* lu = w.layer("uav");
  OGRLayer* lw = w.layer("waypoint");
  OGRLayer* lc = w.layer("cell");
  const RoutesDocument& r = m.routes;
  Transaction tx(ds.get(), path);
  if (schema_version_of(ds.get()) < 2) {
    // Schema 1 -> 2: the sortie column, 1 for the missions already recorded.
    for (OGRLayer* l : {lu, lw}) {
      OGRFieldDefn defn("sortie", OFTInteger);
      defn.SetDefault("1");
      if (l->CreateField(&defn) != OGRERR_NONE) w.fail_output("cannot add the sortie column");
    }
    w.sql("UPDATE heatcover_meta SET value = '2' WHERE key = 'schema_version'");
  }
  // Records made before the coverage columns get them (NULL for their missions), in the
  // same transaction as the mission.
  for (const auto& [name, type] : {std::pair<const char*, OGRFieldType>{"upper_bound", OFTReal},
                                   {"resumes_mission", OFTInteger64}, {"resumes_at_s", OFTReal}})
    if (lm->GetLayerDefn()->GetFieldIndex(name) < 0) w.field(lm, name, type);
  auto mf = w.feature(lm);
  mf->SetField("created_utc", (m.created_utc.empty() ? utc_timestamp_now() : m.created_utc).c_str());
  mf->SetField("heatcover_version", (m.heatcover_version.empty() ? version_string() : m.heatcover_version).c_str());
  mf->SetField("command_line", json_array_text(m.command_line).c_str());
  mf->SetField("options_json", (m.options_json.empty() ? "{}" : m.options_json).c_str());
  mf->SetField("inputs_json", inputs_json(m.inputs).c_str());
  mf->SetField("grid_crs_wkt", m.grid_crs_wkt.c_str());
  mf->SetField("cell_size_m", m.cell_size_m);
  mf->SetField("algorithm", r.algorithm.c_str());
  {
    std::vector<int> ids;
    for (const auto& u : r.uavs)
      if (std::find(ids.begin(), ids.end(), u.uav) == ids.end()) ids.push_back(u.uav);
    mf->SetField("uav_count", static_cast<int>(ids.size()));
  }
  mf->SetField("total_reward", r.total_reward);
  mf->SetField("cover_rate", r.cover_rate);
  mf->SetField("total_length_m", r.total_length_m);
  mf->SetField("speed_mps", r.speed_mps);
  mf->SetField("hover_s", r.hover_s);
  mf->SetField("altitude_m", r.altitude_m);
  mf->SetField("cell_count", static_cast<int>(m.cells.size()));
  if (m.upper_bound >= 0) mf->SetField("upper_bound", m.upper_bound);
  if (m.resumes_mission > 0) {
    mf->SetField("resumes_mission", static_cast<GIntBig>(m.resumes_mission));
    mf->SetField("resumes_at_s", m.resumes_at_s >= 0 ? m.resumes_at_s : 0.0);
  }
  w.add(lm, mf);
  const GIntBig id = mf->GetFID();

  for (const auto& in : m.inputs) {
    auto f = w.feature(li);
    f->SetField("mission", id);
    f->SetField("role", in.role.c_str());
    f->SetField("path", in.path.c_str());
    if (in.size_bytes >= 0) f->SetField("size_bytes", static_cast<GIntBig>(in.size_bytes));
    if (!in.sha256.empty()) f->SetField("sha256", in.sha256.c_str());
    w.add(li, f);
  }
  for (size_t k = 0; k < r.uavs.size(); ++k) {
    const UavRoute& u = r.uavs[k];
    auto f = w.feature(lu);
    f->SetField("mission", id);
    f->SetField("uav", u.uav);
    f->SetField("sortie", u.sortie);
    std::pair<double, double> launch{0, 0};
    if (k < m.launch_lonlat.size()) launch = m.launch_lonlat[k];
    else if (!u.points.empty()) launch = {u.points.front().lon, u.points.front().lat};
    f->SetField("launch_lon", launch.first);
    f->SetField("launch_lat", launch.second);
    f->SetField("endurance_m", u.endurance_m);
    f->SetField("endurance_s", u.endurance_s);
    f->SetField("length_m", u.length_m);
    f->SetField("duration_s", u.duration_s);
    f->SetField("reward", u.reward);
    f->SetField("covered_cells", u.covered_cells);
    f->SetField("algorithm", u.algorithm.c_str());
    OGRLineString line;
    for (const auto& p : u.points) line.addPoint(p.lon, p.lat);
    if (line.getNumPoints() >= 2) f->SetGeometry(&line);
    w.add(lu, f);
    for (const auto& p : u.points) {
      auto g = w.feature(lw);
      g->SetField("mission", id);
      g->SetField("uav", u.uav);
      g->SetField("sortie", u.sortie);
      g->SetField("seq", p.seq);
      g->SetField("row", p.row);
      g->SetField("col", p.col);
      g->SetField("lon", p.lon);
      g->SetField("lat", p.lat);
      g->SetField("altitude_m", r.altitude_m + u.layer_m);
      g->SetField("kind", p.kind.c_str());
      g->SetField("reward", p.reward);
      g->SetField("cum_length_m", p.cum_length_m);
      g->SetField("eta_s", p.eta_s);
      OGRPoint pt(p.lon, p.lat);
      g->SetGeometry(&pt);
      w.add(lw, g);
    }
  }
  for (const auto& c : m.cells) {
    auto f = w.feature(lc);
    f->SetField("mission", id);
    f->SetField("row", c.row);
    f->SetField("col", c.col);
    f->SetField("heat", c.heat);
    f->SetField("reward", c.reward);
    if (!c.class_name.empty()) f->SetField("class", c.class_name.c_str());
    if (c.covered_by) f->SetField("covered_by", c.covered_by);
    OGRPolygon poly;
    OGRLinearRing ring;
    for (const auto& [lon, lat] : c.ring) ring.addPoint(lon, lat);
    poly.addRing(&ring);
    f->SetGeometry(&poly);
    w.add(lc, f);
  }
  append_detection(ds.get(), id, r, path);
  add_mission_layers(w, ds.get(), id, r, !m.cells.empty(), path);
  // The cells searched over all missions: the first launch/cover waypoint of each cell,
  // leaving out what a mission planned after the time another mission resumed it from.
  w.sql(std::string(
            "CREATE VIEW IF NOT EXISTS coverage AS SELECT row, col, mission, uav, sortie, seq, kind, reward, eta_s, "
            "created_utc, lon, lat, times_covered FROM (SELECT w.row AS row, w.col AS col, w.mission AS mission, "
            "w.uav AS uav, ") +
        (lw->GetLayerDefn()->GetFieldIndex("sortie") >= 0 ? "COALESCE(w.sortie, 1)" : "1") +
        " AS sortie, w.seq AS seq, w.kind AS kind, w.reward AS reward, w.eta_s AS eta_s, m.created_utc AS created_utc, "
        "w.lon AS lon, w.lat AS lat, ROW_NUMBER() OVER (PARTITION BY w.row, w.col ORDER BY w.mission, w.eta_s, w.uav) "
        "AS k, COUNT(*) OVER (PARTITION BY w.row, w.col) AS times_covered FROM waypoint w JOIN mission m ON m.id = "
        "w.mission WHERE w.kind IN ('launch', 'cover') AND NOT EXISTS (SELECT 1 FROM mission r WHERE "
        "r.resumes_mission = w.mission AND w.eta_s > r.resumes_at_s)) WHERE k = 1");
  if (!tx.commit()) {
    // COMMIT waits for the readers to finish (the busy handler); past the wait it is a lock.
    if (geo::last_gdal_error().find("locked") != std::string::npos) fail(ExitCode::Output, path, record_locked_message(path));
    w.fail_output("cannot commit the mission");
  }
  geo::clear_gdal_error();
  ds.reset();
  return id;
}

// ---- reading -------------------------------------------------------------------------

SqliteDb open_sqlite_readonly(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(ExitCode::Input, path, "no such file");
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  SqliteDb db(raw);
  if (rc != SQLITE_OK)
    fail(ExitCode::Input, path, std::string("cannot open as SQLite: ") + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  sqlite3_busy_timeout(db.get(), record_lock_wait_ms());
  return db;
}

SqliteStatement prepare(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    const std::string msg = sqlite3_errmsg(db);
    if (msg.find("locked") != std::string::npos)
      fail_here(ExitCode::Input, record_locked_message(""));
    if (msg.find("no such table") != std::string::npos || msg.find("not a database") != std::string::npos)
      fail_here(ExitCode::Data, "not a heatcover mission record (" + msg + ")");
    fail_here(ExitCode::Data, "query failed: " + msg);
  }
  return SqliteStatement(s);
}

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

std::vector<MissionSummary> list_missions(const std::string& path) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  auto st = prepare(db.get(),
                    "SELECT m.id, m.created_utc, m.algorithm, m.uav_count, m.total_reward, m.cover_rate, "
                    "m.total_length_m, (SELECT group_concat(role || '=' || path, ' ') FROM input i "
                    "WHERE i.mission = m.id) FROM mission m ORDER BY m.id");
  std::vector<MissionSummary> out;
  int rc;
  while ((rc = sqlite3_step(st.get())) == SQLITE_ROW) {
    MissionSummary s;
    s.id = sqlite3_column_int64(st.get(), 0);
    s.created_utc = column_text(st.get(), 1);
    s.algorithm = column_text(st.get(), 2);
    s.uav_count = sqlite3_column_int(st.get(), 3);
    s.total_reward = sqlite3_column_double(st.get(), 4);
    s.cover_rate = sqlite3_column_double(st.get(), 5);
    s.total_length_m = sqlite3_column_double(st.get(), 6);
    s.inputs = column_text(st.get(), 7);
    out.push_back(s);
  }
  if (rc != SQLITE_DONE) fail(ExitCode::Data, path, std::string("cannot read missions: ") + sqlite3_errmsg(db.get()));
  return out;
}

namespace {

// Adds every column of the current row of s to o, typed as SQLite holds it.
void add_row(CPLJSONObject& o, sqlite3_stmt* s) {
  for (int i = 0; i < sqlite3_column_count(s); ++i) {
    const std::string name = sqlite3_column_name(s, i);
    switch (sqlite3_column_type(s, i)) {
      case SQLITE_INTEGER: o.Add(name, static_cast<GInt64>(sqlite3_column_int64(s, i))); break;
      case SQLITE_FLOAT: add_json_double(o, name.c_str(), sqlite3_column_double(s, i)); break;
      case SQLITE_NULL: o.AddNull(name); break;
      default: o.Add(name, column_text(s, i)); break;
    }
  }
}

}  // namespace

std::string mission_json(const std::string& path, long long id, bool with_waypoints) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  CPLJSONObject root;
  {
    auto st = prepare(db.get(),
                      "SELECT id, created_utc, heatcover_version, command_line, options_json, grid_crs_wkt, "
                      "cell_size_m, algorithm, uav_count, total_reward, cover_rate, total_length_m, speed_mps, "
                      "hover_s, altitude_m, cell_count FROM mission WHERE id = ?");
    sqlite3_bind_int64(st.get(), 1, id);
    if (sqlite3_step(st.get()) != SQLITE_ROW)
      fail(ExitCode::Data, path, "no mission with id " + std::to_string(id));
    add_row(root, st.get());
    // command_line and options_json hold JSON: embed them as JSON, not as strings.
    for (const char* key : {"command_line", "options_json"}) {
      CPLJSONDocument doc;
      const std::string text = root.GetString(key);
      if (!text.empty() && doc.LoadMemory(text)) {
        root.Delete(key);
        root.Add(std::string(key) == "options_json" ? "options" : key, doc.GetRoot());
      }
    }
  }
  {
    auto st = prepare(db.get(), "SELECT role, path, size_bytes, sha256 FROM input WHERE mission = ? ORDER BY fid");
    sqlite3_bind_int64(st.get(), 1, id);
    CPLJSONArray inputs;
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      CPLJSONObject o;
      add_row(o, st.get());
      inputs.Add(o);
    }
    root.Add("inputs", inputs);
  }
  {
    auto st = prepare(db.get(),
                      "SELECT uav, launch_lon, launch_lat, endurance_m, endurance_s, length_m, duration_s, "
                      "reward, covered_cells, algorithm FROM uav WHERE mission = ? ORDER BY uav");
    auto wst = prepare(db.get(),
                       "SELECT seq, row, col, lon, lat, altitude_m, kind, reward, cum_length_m, eta_s FROM "
                       "waypoint WHERE mission = ? AND uav = ? ORDER BY seq");
    sqlite3_bind_int64(st.get(), 1, id);
    CPLJSONArray uavs;
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      CPLJSONObject o;
      add_row(o, st.get());
      sqlite3_reset(wst.get());
      sqlite3_bind_int64(wst.get(), 1, id);
      sqlite3_bind_int(wst.get(), 2, sqlite3_column_int(st.get(), 0));
      CPLJSONArray wps;
      int count = 0;
      while (sqlite3_step(wst.get()) == SQLITE_ROW) {
        ++count;
        if (!with_waypoints) continue;
        CPLJSONObject w;
        add_row(w, wst.get());
        wps.Add(w);
      }
      o.Add("waypoint_count", count);
      if (with_waypoints) o.Add("waypoints", wps);
      uavs.Add(o);
    }
    root.Add("uavs", uavs);
  }
  return json_text(root) + "\n";
}

}  // namespace heatcover::out
