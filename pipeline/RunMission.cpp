#include "pipeline/RunMission.hpp"

#include <unistd.h>

#include <cpl_json.h>

#include <filesystem>
#include <fstream>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/OutputBatch.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "core/Version.hpp"
#include "export/MissionRecord.hpp"
#include "geo/Tiler.hpp"
#include "pipeline/CoveredCells.hpp"
#include "pipeline/MissionRecording.hpp"
#include "pipeline/QgisOutputs.hpp"
#include "pipeline/RunOutputs.hpp"

namespace fs = std::filesystem;

namespace heatcover::pipeline {
namespace {

const char* kStage = "run";
// The run folder's own record: a GeoPackage, so named .gpkg (GDAL warns about a GeoPackage
// application_id in a file with another extension every time QGIS opens it).
const std::string& kRecordName = run_file::record;
// The name earlier versions gave it: a folder holding only that record still continues it
// (copied into mission.gpkg; the old file is left as it was).
const char* kLegacyRecordName = "mission.sqlite";

// The record this run continues: DIR/mission.gpkg, else a legacy DIR/mission.sqlite; "" if none.
fs::path earlier_record(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / kRecordName, ec)) return dir / kRecordName;
  if (fs::exists(dir / kLegacyRecordName, ec)) return dir / kLegacyRecordName;
  return {};
}

// The hidden working folder beside DIR; removed on every path but success.
class WorkFolder {
 public:
  explicit WorkFolder(const fs::path& target) {
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    path_ = parent / ("." + target.filename().string() + ".run-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(path_, ec);
    if (!fs::create_directories(path_, ec))
      fail(ExitCode::Output, target.string(), "cannot create a working folder beside it: " + ec.message());
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_text(const std::string& path, const std::string& text) {
  write_file_checked(path, text, path);
}

// report.json: the classification report (when there was training) and the plan totals.
std::string run_report(const std::string& classify_report_path, const PlannedMission& m,
                       const std::vector<std::string>& files) {
  // Like the classify report: an empty FeatureCollection carrying the report (see
  // classify/Report.cpp), so that the folder opens cleanly in QGIS and GeoJSON checkers.
  CPLJSONObject root;
  root.Add("type", "FeatureCollection");
  root.Add("features", CPLJSONArray());
  root.Add("heatcover_version", version_string());
  CPLJSONDocument doc;
  if (!classify_report_path.empty() && fs::exists(classify_report_path) &&
      doc.Load(classify_report_path)) {
    CPLJSONObject classify = doc.GetRoot();
    classify.Delete("type");
    classify.Delete("features");
    classify.Delete("heatcover_version");  // the run's, at the top
    root.Add("classify", classify);
  }
  CPLJSONObject plan;
  plan.Add("algorithm", m.plan.algorithm);
  plan.Add("uavs", m.uav_count > 0 ? m.uav_count : static_cast<int>(m.fleet.uavs.size()));
  plan.Add("total_reward", m.routes.total_reward);  // the routes' rounded figures
  plan.Add("cover_rate", m.metrics.cover_rate);
  plan.Add("covered_cells", m.metrics.covered_cells);
  plan.Add("cells", m.graph.vertex_count());
  plan.Add("total_length_m", m.routes.total_length_m);
  plan.Add("upper_bound", m.metrics.upper_bound);
  plan.Add("bound_ratio", m.metrics.bound_ratio);
  if (!m.routes.detection.model.empty()) {
    // Detection (docs/detection.md): E and POS of the plan's passes.
    plan.Add("detection_model", m.routes.detection.model);
    plan.Add("subject", m.routes.detection.subject);
    plan.Add("expected_reward", m.routes.expected_reward);
    if (m.routes.pos >= 0) plan.Add("pos", m.routes.pos);
  }
  CPLJSONArray uavs;
  for (size_t u = 0; u < m.metrics.uavs.size(); ++u) {
    const auto& um = m.metrics.uavs[u];
    CPLJSONObject j;
    j.Add("uav", m.routes.uavs[u].uav);
    if (m.routes.sorties > 1) j.Add("sortie", m.routes.uavs[u].sortie);
    j.Add("start_row", m.fleet.uavs[u].start.row);
    j.Add("start_col", m.fleet.uavs[u].start.col);
    j.Add("reward", m.routes.uavs[u].reward);
    j.Add("covered_cells", um.covered_cells);
    j.Add("length_m", m.routes.uavs[u].length_m);
    j.Add("duration_s", m.routes.uavs[u].duration_s);
    if (m.routes.uavs[u].expected_reward >= 0 && !m.routes.detection.model.empty()) {
      j.Add("expected_reward", m.routes.uavs[u].expected_reward);
      if (m.routes.uavs[u].pos >= 0) j.Add("pos", m.routes.uavs[u].pos);
    }
    uavs.Add(j);
  }
  plan.Add("per_uav", uavs);
  if (m.routes.sorties > 1) {
    plan.Add("sorties", m.routes.sorties);
    plan.Add("turnaround_s", m.routes.turnaround_s);
    plan.Add("day_s", m.routes.day_s);
    CPLJSONArray by_sortie, by_time;
    for (double r : m.routes.reward_by_sortie) by_sortie.Add(r);
    for (double r : m.routes.reward_by_time) by_time.Add(r);
    plan.Add("reward_by_sortie", by_sortie);
    plan.Add("reward_by_time", by_time);
  }
  root.Add("plan", plan);
  CPLJSONArray out;
  for (const auto& f : files) out.Add(f);
  root.Add("files", out);
  return root.Format(CPLJSONObject::PrettyFormat::Pretty) + "\n";
}

}  // namespace

void validate(const RunOptions& o) {
  const ScopedStage stage(kStage);
  if (o.output_dir.empty()) fail(ExitCode::Usage, "", "no output folder given (-o DIR)");
  if (o.image.empty() && o.classify.landcover.empty())
    fail(ExitCode::Usage, "", "no image given (heatcover run IMAGE --labels LABELS -o DIR)");
  // The stages' own checks, as the stages will see their options (run names their files).
  classify::ClassifyOptions c = o.classify;
  c.image = o.image;
  c.output = "heat.tif";
  c.classes_format.clear();
  classify::validate(c);
  validate(o.plan);
  out::ExportOptions e = o.export_options;
  e.uav = 0;
  out::validate(e);
  geo::PixelReadOptions cells_read;
  cells_read.max_pixels_per_cell = o.cells_max_pixels_per_cell;
  geo::validate(cells_read);
  // An unbudgeted return home.
  if (o.export_options.end == out::MissionEnd::Rtl && !o.plan.return_to_launch)
    fail(ExitCode::Usage, "", "--end rtl with --no-return: the way home would not be budgeted; use --end land or --end loiter");
}

RunResult run_mission(const RunOptions& o, const ProgressFn& progress) {
  const DefaultStage stage(kStage);
  validate(o);
  const fs::path dir(o.output_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    fail(ExitCode::Output, o.output_dir, "exists and is not a folder");
  // Refuse before any work: files run would replace (mission.gpkg is appended to).
  if (fs::is_directory(dir, ec) && !o.overwrite) {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name != kRecordName && name != kLegacyRecordName && name[0] != '.')
        fail(ExitCode::Output, o.output_dir,
             "folder is not empty (holds " + name + "); use --overwrite to replace heatcover's files in it");
    }
  }
  for (const auto& r : o.records) out::check_record_appendable(r);
  // The run folder's own record, when an earlier run left one (the folder may not exist yet).
  if (!earlier_record(dir).empty()) out::check_record_appendable(earlier_record(dir).string());

  WorkFolder work(dir);
  // The working folder is the unit here: its files are read back by the later stages, and
  // only a complete folder is moved into DIR.
  const ImmediateOutputs immediate;
  RunResult result;

  // 1. tile: the cell grid with per-band statistics (what classify reuses).
  const bool have_image = !o.image.empty();
  if (have_image) {
    geo::TileOptions t;
    t.image = o.image;
    t.output = work.file(run_file::cells);
    t.grid = o.classify.grid;
    t.read.src_nodata = o.classify.src_nodata;
    t.read.max_pixels_per_cell = o.cells_max_pixels_per_cell;
    t.threads = o.classify.threads;
    const geo::TileResult tiled = geo::tile_image(t, scaled(progress, 0.0, 0.15));
    const ScopedStage tile_stage("tile");  // the cell grid's style, as `tile` adds it
    style_cell_grid(t.output, tiled.driver);
  }
  report_progress(progress, 0.15, "tiled");

  // 2. classify onto the same grid (classify derives it from the image exactly as tile
  // does, so run and the shell pipe classify -> plan -> export give the same heat).
  classify::ClassifyOptions c = o.classify;
  c.image = o.image;
  c.output = work.file(run_file::heat);
  c.classes_out = work.file(run_file::classes);
  c.classes_format.clear();
  const std::string classify_report = work.file("classify-report.json");
  c.report = (c.labels.empty() ? std::string() : classify_report);
  c.overwrite = false;
  result.classification = classify::run_classify(c, scaled(progress, 0.15, 0.5));
  style_classify_outputs(c, result.classification);
  {
    const ScopedStage classify_stage("classify");  // the summary line `classify` prints
    log_info(result.classification.summary);
  }

  // 3. plan on the heat raster just written.
  PlanOptions p = o.plan;
  p.heat_path = work.file(run_file::heat);
  {
    const ScopedStage plan_stage("plan");
    result.mission = plan_mission(p, scaled(progress, 0.5, 0.85));
    write_routes_geojson(result.mission.routes, work.file(run_file::routes), out::RoutesWriteOptions{});
  }

  // 4. export for QGIS and the ground stations, and the quick look.
  {
    const ScopedStage export_stage("export");
    // Export what the file says (coordinates rounded as written), so every format matches
    // routes.geojson exactly, as it does when the stages are chained through files or pipes.
    result.mission.routes = out::read_routes_geojson(work.file(run_file::routes));
    out::ExportAllOptions ea = run_export_all_options(o.export_options);
    ea.export_options.heat_path = work.file(run_file::heat);
    ea.export_options.overwrite = false;
    out::export_all(result.mission.routes, work.path().string(), ea);
  }
  report_progress(progress, 0.92, "exported");

  // 5. the mission record: DIR/mission.gpkg keeps the missions of earlier runs.
  RunFacts facts;
  facts.image = have_image;
  facts.class_names = !result.classification.heat.class_names.empty();
  const std::vector<std::string> names = run_output_names(result.mission.routes, facts, o.export_options);
  const std::string existing_record = earlier_record(dir).string();
  ec.clear();
  if (!existing_record.empty()) fs::copy_file(existing_record, work.file(kRecordName), ec);
  if (ec) fail(ExitCode::Output, existing_record, "cannot copy the mission record: " + ec.message());
  RecordInputs inputs;
  inputs.files = {{"image", o.image},           {"labels", o.classify.labels},
                  {"class-map", o.classify.label_options.class_map},
                  {"model", o.classify.model_in}, {"landcover", o.classify.landcover},
                  {"no-fly", o.plan.no_fly_path}, {"launch-file", o.launch_file}, {"resume", o.plan.resume_path}};
  for (const auto& src : o.plan.covered_sources) inputs.files.push_back({"covered", parse_covered_source(src).path});
  CPLJSONObject extra, classify_json;
  classify_json.Add("profile", o.classify.profile);
  classify_json.Add("cell_size_m", o.classify.grid.cell_size_m);
  classify_json.Add("class_field", o.classify.label_options.class_field);
  classify_json.Add("folds", o.classify.svm.folds);
  extra.Add("classify", classify_json);
  extra.Add("output_dir", dir.string());
  std::string extra_text = extra.Format(CPLJSONObject::PrettyFormat::Plain);
  extra_text = extra_text.substr(1, extra_text.size() - 2);  // members only, without { }
  const std::string options_json = plan_options_json(p, extra_text);
  const out::MissionRecord record = [&] {
    const ScopedStage plan_stage("plan");  // the inputs are hashed as `plan --record` does
    return make_mission_record(result.mission, p, inputs, options_json);
  }();
  {
    const ScopedStage record_stage("record");
    result.mission_id = out::append_mission(work.file(kRecordName), record);
  }

  write_text(work.file(run_file::report), run_report(classify_report, result.mission, names));
  fs::remove(classify_report, ec);
  // Every output of the table, before anything moves: a stage that skipped one is a bug.
  require_run_outputs(work.path().string(), dir.string(), names);
  result.files_summary = run_outputs_summary(result.mission.routes, facts, o.export_options);

  // 6. move everything into DIR (each rename is atomic), then the extra records.
  report_progress(progress, 0.97, "moving into place");
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) fail(ExitCode::Output, o.output_dir, "cannot create the folder");
  for (const auto& name : names) {
    const fs::path from = work.path() / name;
    fs::rename(from, dir / name, ec);
    if (ec) fail(ExitCode::Output, (dir / name).string(), "cannot move into place: " + ec.message());
    result.files.push_back((dir / name).string());
    // heat.tif's class names travel in its side file.
    if (name == run_file::heat && fs::exists(from.string() + ".aux.xml", ec))
      fs::rename(from.string() + ".aux.xml", (dir / name).string() + ".aux.xml", ec);
  }
  for (const auto& r : o.records) {
    if (fs::equivalent(r, dir / kRecordName, ec)) continue;
    const ScopedStage record_stage("record");
    out::append_mission(r, record);
  }
  report_progress(progress, 1.0, "done");
  return result;
}

}  // namespace heatcover::pipeline
