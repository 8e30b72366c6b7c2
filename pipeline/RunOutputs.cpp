#include "pipeline/RunOutputs.hpp"

#include <algorithm>
#include <filesystem>

#include "core/Error.hpp"
#include "export/FormatRegistry.hpp"

namespace heatcover::pipeline {
namespace {

using W = RunOutputWhen;

bool per_uav(const RunOutput& o) {
  const out::ExportFormat* f = o.export_format.empty() ? nullptr : out::find_export_format(o.export_format);
  return f && f->per_uav;
}

const char* condition(RunOutputWhen w) {
  switch (w) {
    case W::Always: return "";
    case W::WithImage: return " (only with IMAGE)";
    case W::WithClassNames: return " (when the classes have names)";
  }
  return "";
}

}  // namespace

const std::vector<RunOutput>& run_outputs() {
  static const std::vector<RunOutput> table = {
      {run_file::cells, "tile", "", W::WithImage, "layer cells: the cell grid (valid fraction, per-band mean and std)"},
      {run_file::classes, "classify", "", W::Always, "layer classes: the cells with class, heat, reward, labelled"},
      {run_file::heat, "classify", "", W::Always, "the heat raster (+ heat.tif.aux.xml when GDAL writes one)"},
      {"heat.qml", "classify", "", W::Always, "QGIS style of band 1 (heat)"},
      {"heat.class.qml", "classify", "", W::WithClassNames, "QGIS style of band 2 (named classes)"},
      {run_file::routes, "plan", "", W::Always, "the routes"},
      {"routes.kml", "export", "kml", W::Always, "routes, waypoints and covered cells for Google Earth / QGIS"},
      {"uav<K>.plan", "export", "plan", W::Always, "one QGroundControl plan per UAV (and sortie)"},
      {"uav<K>.waypoints", "export", "waypoints", W::Always, "one QGC WPL 110 file per UAV (and sortie)"},
      {"uav<K>.kmz", "export", "dji", W::Always, "one DJI WPML mission per UAV (and sortie) for DJI Pilot 2 / DJI Fly; -part<N> past the app's waypoint ceiling"},
      {"uav<K>.csv", "export", "litchi", W::Always, "one Litchi mission per UAV (and sortie); -part<N> past 99 waypoints"},
      {run_file::quicklook, "export", "", W::Always, "the mission at a glance"},
      {run_file::report, "run", "", W::Always, "the classification report (with labels), the plan's totals, these files"},
      {run_file::record, "record", "", W::Always, "the folder's mission record; each run appends one mission"},
  };
  return table;
}

bool expected(const RunOutput& o, const RunFacts& facts) {
  switch (o.when) {
    case W::Always: return true;
    case W::WithImage: return facts.image;
    case W::WithClassNames: return facts.class_names;
  }
  return true;
}

std::vector<std::string> run_output_names(const out::RoutesDocument& routes, const RunFacts& facts,
                                          const out::ExportOptions& export_options) {
  std::vector<std::string> names;
  for (const auto& o : run_outputs()) {
    if (!expected(o, facts)) continue;
    if (o.export_format.empty()) {
      names.push_back(o.name);
      continue;
    }
    for (auto& n : out::export_all_names(routes, out::ExportAllFile{o.export_format, o.name}, export_options))
      names.push_back(n);
  }
  return names;
}

void require_run_outputs(const std::string& work_dir, const std::string& dest_dir,
                         const std::vector<std::string>& names) {
  std::error_code ec;
  for (const auto& name : names)
    if (!std::filesystem::is_regular_file(std::filesystem::path(work_dir) / name, ec))
      fail(ExitCode::Internal, (std::filesystem::path(dest_dir) / name).string(),
           "expected output was not written; nothing was moved into the folder");
}

out::ExportAllOptions run_export_all_options(const out::ExportOptions& export_options) {
  out::ExportAllOptions ea;
  ea.export_options = export_options;
  ea.files.clear();
  for (const auto& o : run_outputs())
    if (!o.export_format.empty()) ea.files.push_back({o.export_format, o.name});
  ea.quicklook_name = run_file::quicklook;
  return ea;
}

std::string run_outputs_help() {
  size_t width = 0;
  for (const auto& o : run_outputs()) width = std::max(width, o.name.size());
  std::string out;
  for (const auto& o : run_outputs())
    out += "  " + o.name + std::string(width + 2 - o.name.size(), ' ') + o.summary +
           (o.export_format.empty() ? " [" + o.writer + "]" : " [export -of " + o.export_format + "]") +
           condition(o.when) + "\n";
  return out;
}

std::string run_outputs_summary(const out::RoutesDocument& routes, const RunFacts& facts,
                                const out::ExportOptions& export_options) {
  std::string out;
  for (const auto& o : run_outputs()) {
    if (!expected(o, facts)) continue;
    // Per-UAV files: how many (more than the UAVs when a route is split at a waypoint ceiling).
    const size_t files =
        per_uav(o) ? out::export_all_names(routes, out::ExportAllFile{o.export_format, o.name}, export_options).size() : 1;
    const std::string item = per_uav(o) ? std::to_string(files) + " x " + o.name : o.name;
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

}  // namespace heatcover::pipeline
