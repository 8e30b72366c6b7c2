// Detection rows of the mission record (export/RecordDetection.hpp).
#include "export/RecordDetection.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "export/JsonText.hpp"
#include "export/MissionRecord.hpp"
#include "export/Sqlite.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::out {
namespace {

void sql(GDALDataset* ds, const std::string& statement, const std::string& path) {
  geo::clear_gdal_error();
  OGRLayer* r = ds->ExecuteSQL(statement.c_str(), nullptr, nullptr);
  if (r) ds->ReleaseResultSet(r);
  if (!geo::last_gdal_error().empty())
    fail(ExitCode::Output, path, "cannot write the detection rows: " + geo::last_gdal_error());
}

std::string num(double v) {
  if (v < 0 || !std::isfinite(v)) return "NULL";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string any_num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", std::isfinite(v) ? v : 0.0);
  return b;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool has_table(sqlite3* db, const std::string& name) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT 1 FROM sqlite_master WHERE name = ?", -1, &raw, nullptr) != SQLITE_OK) return false;
  SqliteStatement st(raw);
  sqlite3_bind_text(st.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(st.get()) == SQLITE_ROW;
}

}  // namespace

void append_detection(GDALDataset* ds, long long id, const RoutesDocument& r, const std::string& path) {
  if (r.detection.model.empty()) return;
  sql(ds,
      "CREATE TABLE IF NOT EXISTS mission_detection (mission INTEGER PRIMARY KEY NOT NULL, model TEXT, pod REAL, "
      "sweep_width_m REAL, sweep_width_by_class TEXT, subject TEXT, expected_reward REAL, pos REAL)",
      path);
  sql(ds,
      "CREATE TABLE IF NOT EXISTS detection_pass (mission INTEGER NOT NULL, uav INTEGER, sortie INTEGER, seq INTEGER, "
      "row INTEGER, col INTEGER, pod REAL, pod_cum REAL)",
      path);
  sql(ds, "CREATE INDEX IF NOT EXISTS detection_pass_mission_idx ON detection_pass (mission)", path);
  // Per cell: the passes of missions with a model and the largest PODcum a plan reported
  // (exact when each mission was planned with --covered on the earlier ones).
  sql(ds,
      "CREATE VIEW IF NOT EXISTS detection_coverage AS SELECT row, col, COUNT(*) AS passes, MAX(pod_cum) AS pod_cum "
      "FROM detection_pass GROUP BY row, col",
      path);
  std::string by_class;
  if (!r.detection.sweep_width_by_class.empty()) {
    CPLJSONObject o;
    for (const auto& [name, w] : r.detection.sweep_width_by_class) o.Add(name, w);
    by_class = quoted(json_text(o, false));
  }
  sql(ds,
      "INSERT INTO mission_detection VALUES (" + std::to_string(id) + ", " + quoted(r.detection.model) + ", " +
          num(r.detection.pod) + ", " + num(r.detection.sweep_width_m) + ", " + (by_class.empty() ? "NULL" : by_class) +
          ", " + quoted(r.detection.subject) + ", " + any_num(r.expected_reward) + ", " + num(r.pos) + ")",
      path);
  for (const auto& u : r.uavs)
    for (const auto& p : u.points) {
      if (p.pod < 0) continue;
      sql(ds,
          "INSERT INTO detection_pass VALUES (" + std::to_string(id) + ", " + std::to_string(u.uav) + ", " +
              std::to_string(u.sortie) + ", " + std::to_string(p.seq) + ", " + std::to_string(p.row) + ", " +
              std::to_string(p.col) + ", " + num(p.pod) + ", " + num(p.pod_cum) + ")",
          path);
    }
}

std::vector<DetectionProgress> record_detection_progress(const std::string& path) {
  const ScopedPath file(path);
  SqliteDb db = open_sqlite_readonly(path);
  if (!has_table(db.get(), "mission_detection")) return {};
  auto st = prepare(db.get(),
                    "SELECT m.id, d.model, d.subject, COALESCE(d.expected_reward, m.total_reward), d.pos FROM mission m "
                    "LEFT JOIN mission_detection d ON d.mission = m.id ORDER BY m.id");
  std::vector<DetectionProgress> out;
  double e = 0, pos = 0;
  bool pos_known = true;
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    DetectionProgress p;
    p.mission = sqlite3_column_int64(st.get(), 0);
    p.model = column_text(st.get(), 1);
    p.subject = column_text(st.get(), 2);
    p.expected_reward = sqlite3_column_double(st.get(), 3);
    p.pos = sqlite3_column_type(st.get(), 4) == SQLITE_NULL ? -1 : sqlite3_column_double(st.get(), 4);
    e += p.expected_reward;
    if (p.pos < 0) pos_known = false;
    pos += p.pos;
    p.day_expected_reward = e;
    p.day_pos = pos_known ? pos : -1;
    out.push_back(p);
  }
  return out;
}

std::vector<CellDetection> record_cell_detection(const std::string& path) {
  const ScopedPath file(path);
  SqliteDb db = open_sqlite_readonly(path);
  const bool detection = has_table(db.get(), "mission_detection");
  const std::string pod = detection
                              ? "CASE WHEN EXISTS (SELECT 1 FROM mission_detection d WHERE d.mission = w.mission) THEN "
                                "(SELECT p.pod FROM detection_pass p WHERE p.mission = w.mission AND p.uav = w.uav AND "
                                "p.sortie = COALESCE(w.sortie, 1) AND p.seq = w.seq) ELSE 1 END"
                              : "1";
  auto st = prepare(db.get(),
                    "SELECT w.row, w.col, " + pod +
                        " FROM waypoint w WHERE w.kind IN ('launch', 'cover') AND NOT EXISTS (SELECT 1 FROM mission r "
                        "WHERE r.resumes_mission = w.mission AND w.eta_s > r.resumes_at_s) ORDER BY w.mission, w.eta_s, w.uav");
  std::map<std::pair<int, int>, CellDetection> cells;
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    const int row = sqlite3_column_int(st.get(), 0), col = sqlite3_column_int(st.get(), 1);
    if (sqlite3_column_type(st.get(), 2) == SQLITE_NULL) continue;  // a repeated waypoint that was no pass
    const double p = sqlite3_column_double(st.get(), 2);
    CellDetection& c = cells[{row, col}];
    c.row = row, c.col = col;
    ++c.passes;
    c.pod_cum = 1 - (1 - c.pod_cum) * (1 - p);
  }
  std::vector<CellDetection> out;
  for (const auto& [key, c] : cells) out.push_back(c);
  return out;
}

std::string record_subject(const std::string& path) {
  const ScopedPath file(path);
  SqliteDb db = open_sqlite_readonly(path);
  if (!has_table(db.get(), "mission_detection")) return "many";
  auto st = prepare(db.get(), "SELECT d.subject FROM mission m JOIN mission_detection d ON d.mission = m.id ORDER BY m.id DESC LIMIT 1");
  if (sqlite3_step(st.get()) == SQLITE_ROW) return column_text(st.get(), 0) == "one" ? "one" : "many";
  return "many";
}

}  // namespace heatcover::out
