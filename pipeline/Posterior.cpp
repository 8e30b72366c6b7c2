// missions --posterior (pipeline/Posterior.hpp).
#include "pipeline/Posterior.hpp"

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "export/MissionRecord.hpp"
#include "export/QgisStyles.hpp"
#include "export/RecordDetection.hpp"
#include "export/Sqlite.hpp"
#include "geo/HeatRaster.hpp"
#include "plan/Detection.hpp"

namespace heatcover::pipeline {
namespace {

// The heat input of the record's last mission ("" when it has none and none is required).
std::string recorded_heat(const std::string& path, bool required) {
  const ScopedPath file(path);
  out::SqliteDb db = out::open_sqlite_readonly(path);
  auto st = out::prepare(db.get(), "SELECT MAX(id) FROM mission");
  if (sqlite3_step(st.get()) != SQLITE_ROW || sqlite3_column_type(st.get(), 0) == SQLITE_NULL)
    fail(ExitCode::Data, path, "the record holds no mission: nothing was searched (plan --record adds one)");
  const long long last = sqlite3_column_int64(st.get(), 0);
  auto in = out::prepare(db.get(), "SELECT path FROM input WHERE role = 'heat' AND mission = " + std::to_string(last));
  if (sqlite3_step(in.get()) != SQLITE_ROW) {
    if (!required) return "";
    fail(ExitCode::Data, path, "mission " + std::to_string(last) + " records no heat raster: give --heat HEAT.tif");
  }
  return out::column_text(in.get(), 0);
}

}  // namespace

PosteriorResult write_posterior(const PosteriorOptions& o) {
  const DefaultStage stage("missions");
  PosteriorResult r;
  const std::string recorded = recorded_heat(o.record_path, o.heat_path.empty());
  r.heat_path = o.heat_path.empty() ? recorded : o.heat_path;
  geo::HeatRaster heat = geo::read_heat_raster(r.heat_path);
  const auto cells = out::record_cell_detection(o.record_path);
  std::vector<double> pod_cum(heat.heat.size(), 0.0);
  for (const auto& c : cells) {
    if (c.row < 0 || c.col < 0 || c.row >= heat.grid.rows || c.col >= heat.grid.cols) continue;
    pod_cum[size_t(c.row) * heat.grid.cols + c.col] = c.pod_cum;
    ++r.cells_passed;
  }
  r.one_subject = out::record_subject(o.record_path) == "one";
  heat.heat = plan::posterior_heat(heat.heat, pod_cum, r.one_subject);
  geo::HeatWriteOptions wo;
  wo.overwrite = o.overwrite;
  wo.creation_options = o.creation_options;
  geo::write_heat_raster(heat, o.output, wo);
  out::write_heat_styles(o.output, heat.class_names, o.overwrite);
  return r;
}

}  // namespace heatcover::pipeline
