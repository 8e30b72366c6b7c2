// The mission record over time: the coverage view read back, progress per mission, the
// coverage as a polygon layer, and where the UAVs of a mission are at a given time.
#include <ogr_geometry.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "export/MissionRecord.hpp"
#include "export/QgisStyles.hpp"
#include "export/Sqlite.hpp"
#include "geo/Gdal.hpp"
#include "geo/StagedWrite.hpp"

namespace heatcover::out {
namespace {

bool has_column(sqlite3* db, const std::string& table, const std::string& column) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, ("PRAGMA table_info(\"" + table + "\")").c_str(), -1, &raw, nullptr) != SQLITE_OK) return false;
  SqliteStatement st(raw);
  while (sqlite3_step(st.get()) == SQLITE_ROW)
    if (column_text(st.get(), 1) == column) return true;
  return false;
}

bool has_table(sqlite3* db, const std::string& name) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT 1 FROM sqlite_master WHERE name = ?", -1, &raw, nullptr) != SQLITE_OK) return false;
  SqliteStatement st(raw);
  sqlite3_bind_text(st.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(st.get()) == SQLITE_ROW;
}

void require_coverage_view(sqlite3* db, const std::string& path) {
  if (!has_table(db, "mission")) fail(ExitCode::Data, path, "not a heatcover mission record (no table 'mission')");
  if (!has_table(db, "coverage"))
    fail(ExitCode::Data, path,
         "the record has no coverage view (made by an older heatcover: append a mission with this one to add it)");
}

}  // namespace

std::vector<CoveredCell> read_coverage(const std::string& path) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  require_coverage_view(db.get(), path);
  auto st = prepare(db.get(),
                    "SELECT row, col, mission, uav, sortie, seq, kind, reward, eta_s, created_utc, lon, lat, times_covered "
                    "FROM coverage ORDER BY mission, uav, eta_s, row, col");
  std::vector<CoveredCell> out;
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    CoveredCell c;
    c.row = sqlite3_column_int(st.get(), 0);
    c.col = sqlite3_column_int(st.get(), 1);
    c.mission = sqlite3_column_int64(st.get(), 2);
    c.uav = sqlite3_column_int(st.get(), 3);
    c.sortie = sqlite3_column_int(st.get(), 4);
    c.seq = sqlite3_column_int(st.get(), 5);
    c.kind = column_text(st.get(), 6);
    c.reward = sqlite3_column_double(st.get(), 7);
    c.eta_s = sqlite3_column_double(st.get(), 8);
    c.created_utc = column_text(st.get(), 9);
    c.lon = sqlite3_column_double(st.get(), 10);
    c.lat = sqlite3_column_double(st.get(), 11);
    c.times_covered = sqlite3_column_int(st.get(), 12);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<MissionProgress> record_progress(const std::string& path) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  require_coverage_view(db.get(), path);
  std::map<long long, MissionProgress> by_id;
  {
    const bool bound = has_column(db.get(), "mission", "upper_bound");
    auto st = prepare(db.get(), std::string("SELECT id, ") + (bound ? "upper_bound" : "NULL") + " FROM mission ORDER BY id");
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      MissionProgress p;
      p.mission = sqlite3_column_int64(st.get(), 0);
      if (sqlite3_column_type(st.get(), 1) != SQLITE_NULL) p.upper_bound = sqlite3_column_double(st.get(), 1);
      by_id[p.mission] = p;
    }
  }
  {
    auto st = prepare(db.get(), "SELECT mission, COUNT(*), SUM(reward) FROM coverage GROUP BY mission");
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      MissionProgress& p = by_id[sqlite3_column_int64(st.get(), 0)];
      p.cells = sqlite3_column_int64(st.get(), 1);
      p.reward = sqlite3_column_double(st.get(), 2);
    }
  }
  {
    auto st = prepare(db.get(), "SELECT mission, SUM(CASE WHEN reward > 0 THEN reward ELSE 0 END) FROM cell GROUP BY mission");
    while (sqlite3_step(st.get()) == SQLITE_ROW) by_id[sqlite3_column_int64(st.get(), 0)].heat_total = sqlite3_column_double(st.get(), 1);
  }
  std::vector<MissionProgress> out;
  MissionProgress all;
  all.mission = 0;
  bool bounds = !by_id.empty();
  for (auto& [id, p] : by_id) {
    p.reward = std::round(p.reward * 1000) / 1000;
    all.cells += p.cells;
    all.reward += p.reward;
    all.heat_total = std::max(all.heat_total, p.heat_total);
    if (p.upper_bound < 0) bounds = false;
    else all.upper_bound = (all.upper_bound < 0 ? 0 : all.upper_bound) + p.upper_bound;
    out.push_back(p);
  }
  if (!bounds) all.upper_bound = -1;
  all.reward = std::round(all.reward * 1000) / 1000;
  out.push_back(all);
  return out;
}

void write_coverage_layer(const std::string& path, const std::string& output, const std::string& format, bool overwrite) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  geo::init_gdal();
  const std::vector<CoveredCell> cells = read_coverage(path);
  // Cell squares: the centre in the mission's grid CRS +- half a cell, back to WGS84.
  std::map<long long, std::pair<std::string, double>> grid_of;
  {
    SqliteDb db = open_sqlite_readonly(path);
    auto st = prepare(db.get(), "SELECT id, grid_crs_wkt, cell_size_m FROM mission");
    while (sqlite3_step(st.get()) == SQLITE_ROW)
      grid_of[sqlite3_column_int64(st.get(), 0)] = {column_text(st.get(), 1), sqlite3_column_double(st.get(), 2)};
  }
  std::string drv_name = format;
  if (drv_name.empty()) {
    const std::string ext = lower(std::filesystem::path(output).extension().string());
    drv_name = ext == ".geojson" || ext == ".json" ? "GeoJSON" : ext == ".shp" ? "ESRI Shapefile" : ext == ".csv" ? "CSV" : "GPKG";
  }
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(drv_name.c_str());
  if (!drv) fail(ExitCode::Usage, output, "no GDAL vector driver '" + drv_name + "'");
  AtomicOutput out(output, overwrite);
  {
    geo::clear_gdal_error();
    geo::GdalStaging staged(out.temp_path(), drv_name);
    geo::DatasetPtr ds(drv->Create(staged.path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) fail(ExitCode::Output, output, "cannot create: " + geo::last_gdal_error());
    OGRSpatialReference wgs = geo::wgs84();
    OGRLayer* l = ds->CreateLayer("coverage", &wgs, wkbPolygon, nullptr);
    if (!l) fail(ExitCode::Output, output, "cannot create layer coverage: " + geo::last_gdal_error());
    auto field = [&](const char* n, OGRFieldType t) { geo::create_field(l, n, t, output); };
    for (const char* n : {"row", "col"}) field(n, OFTInteger);
    field("mission", OFTInteger64);
    for (const char* n : {"uav", "sortie"}) field(n, OFTInteger);
    field("kind", OFTString);
    for (const char* n : {"reward", "heat", "eta_s"}) field(n, OFTReal);
    field("created_utc", OFTString);
    field("times_covered", OFTInteger);
    std::map<long long, std::pair<geo::TransformPtr, geo::TransformPtr>> transforms;
    for (const auto& c : cells) {
      const auto g = grid_of.find(c.mission);
      if (g == grid_of.end() || g->second.first.empty() || !(g->second.second > 0))
        fail(ExitCode::Data, path, "mission " + std::to_string(c.mission) + " has no grid CRS or cell size");
      auto& tr = transforms[c.mission];
      if (!tr.first) {
        OGRSpatialReference grid;
        if (grid.importFromWkt(g->second.first.c_str()) != OGRERR_NONE)
          fail(ExitCode::Crs, path, "mission " + std::to_string(c.mission) + ": grid CRS is not valid WKT");
        grid.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        tr.first = geo::make_transform(wgs, grid);
        tr.second = geo::make_transform(grid, wgs);
      }
      double x = c.lon, y = c.lat;
      if (!tr.first->Transform(1, &x, &y)) fail(ExitCode::Crs, path, "cannot transform a waypoint to its grid CRS");
      const double h = g->second.second / 2;
      double xs[5] = {x - h, x - h, x + h, x + h, x - h}, ys[5] = {y + h, y - h, y - h, y + h, y + h};
      if (!tr.second->Transform(5, xs, ys)) fail(ExitCode::Crs, path, "cannot transform a cell to WGS84");
      OGRLinearRing ring;
      for (int i = 0; i < 5; ++i) ring.addPoint(xs[i], ys[i]);
      OGRPolygon poly;
      poly.addRing(&ring);
      geo::FeaturePtr f(OGRFeature::CreateFeature(l->GetLayerDefn()));
      f->SetField("row", c.row);
      f->SetField("col", c.col);
      f->SetField("mission", static_cast<GIntBig>(c.mission));
      f->SetField("uav", c.uav);
      f->SetField("sortie", c.sortie);
      f->SetField("kind", c.kind.c_str());
      f->SetField("reward", c.reward);
      // The heat the reward came from (r = 10 h - 2, r = 10 for heat 1), for the heat style.
      f->SetField("heat", c.reward >= 10 - 1e-9 ? 1.0 : std::clamp((c.reward + 2) / 10, 0.0, 1.0));
      f->SetField("eta_s", c.eta_s);
      f->SetField("created_utc", c.created_utc.c_str());
      f->SetField("times_covered", c.times_covered);
      f->SetGeometry(&poly);
      if (l->CreateFeature(f.get()) != OGRERR_NONE)
        fail(ExitCode::Output, output, "cannot write a cell: " + geo::last_gdal_error());
    }
    if (drv_name == "GPKG")
      add_layer_styles(ds.get(), {{"coverage", "", "heatcover coverage", cells_heat_qml("heat"),
                                   "heatcover: searched cells by heat", true}},
                       output);
    geo::clear_gdal_error();
    ds.reset();
    staged.finish(output);
  }
  out.commit();
}

long long last_mission(const std::string& path) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  auto st = prepare(db.get(), "SELECT MAX(id) FROM mission");
  if (sqlite3_step(st.get()) != SQLITE_ROW || sqlite3_column_type(st.get(), 0) == SQLITE_NULL)
    fail(ExitCode::Data, path, "the record holds no mission");
  return sqlite3_column_int64(st.get(), 0);
}

std::vector<UavPositionAt> positions_at(const std::string& path, long long mission, double t_s) {
  const DefaultStage stage("missions");
  const ScopedPath file(path);  // the record: prepare() names it
  SqliteDb db = open_sqlite_readonly(path);
  double hover_s = 0;
  {
    auto st = prepare(db.get(), "SELECT hover_s FROM mission WHERE id = ?");
    sqlite3_bind_int64(st.get(), 1, mission);
    if (sqlite3_step(st.get()) != SQLITE_ROW) fail(ExitCode::Data, path, "no mission " + std::to_string(mission) + " in the record");
    hover_s = sqlite3_column_double(st.get(), 0);
  }
  const bool sorties = has_column(db.get(), "waypoint", "sortie");
  struct Wp {
    double lon, lat, cum, eta;
    bool hover;
  };
  struct UavRow {
    double endurance_m = 0, endurance_s = 0;
    std::map<int, std::vector<Wp>> by_sortie;
  };
  std::map<int, UavRow> uavs;
  {
    auto st = prepare(db.get(), "SELECT uav, endurance_m, endurance_s FROM uav WHERE mission = ?");
    sqlite3_bind_int64(st.get(), 1, mission);
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      UavRow& u = uavs[sqlite3_column_int(st.get(), 0)];
      u.endurance_m = sqlite3_column_double(st.get(), 1);
      u.endurance_s = sqlite3_column_double(st.get(), 2);
    }
  }
  {
    auto st = prepare(db.get(),
                      std::string("SELECT uav, ") + (sorties ? "COALESCE(sortie, 1)" : "1") +
                          ", lon, lat, cum_length_m, eta_s, kind FROM waypoint WHERE mission = ? ORDER BY uav, " +
                          (sorties ? "COALESCE(sortie, 1), " : "") + "seq");
    sqlite3_bind_int64(st.get(), 1, mission);
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      const std::string kind = column_text(st.get(), 6);
      uavs[sqlite3_column_int(st.get(), 0)].by_sortie[sqlite3_column_int(st.get(), 1)].push_back(
          {sqlite3_column_double(st.get(), 2), sqlite3_column_double(st.get(), 3), sqlite3_column_double(st.get(), 4),
           sqlite3_column_double(st.get(), 5), kind != "transit"});
    }
  }
  std::vector<UavPositionAt> out;
  for (const auto& [id, u] : uavs)
    for (const auto& [sortie, w] : u.by_sortie) {
      if (w.empty() || t_s >= w.back().eta) continue;  // landed (or not this sortie yet: below)
      if (t_s < w.front().eta && sortie > 1) continue;
      UavPositionAt p;
      p.uav = id;
      p.sortie = sortie;
      p.lon = w.front().lon, p.lat = w.front().lat;
      for (size_t i = 0; i < w.size(); ++i) {
        if (t_s < w[i].eta) break;
        p.lon = w[i].lon, p.lat = w[i].lat, p.flown_m = w[i].cum;
        const double dep = w[i].eta + (w[i].hover ? hover_s : 0);
        if (t_s <= dep || i + 1 == w.size()) break;
        if (t_s < w[i + 1].eta) {
          const double f = std::clamp((t_s - dep) / (w[i + 1].eta - dep), 0.0, 1.0);
          p.lon = w[i].lon + f * (w[i + 1].lon - w[i].lon);
          p.lat = w[i].lat + f * (w[i + 1].lat - w[i].lat);
          p.flown_m = w[i].cum + f * (w[i + 1].cum - w[i].cum);
          break;
        }
      }
      char b[64];
      if (u.endurance_m > 0) {
        std::snprintf(b, sizeof b, "%.1fm", std::max(0.0, u.endurance_m - p.flown_m));
        p.endurance_left = b;
      } else if (u.endurance_s > 0) {
        std::snprintf(b, sizeof b, "%.1fs", std::max(0.0, u.endurance_s - std::max(0.0, t_s)));
        p.endurance_left = b;
      }
      out.push_back(p);
      break;  // one sortie at a time
    }
  return out;
}

}  // namespace heatcover::out
