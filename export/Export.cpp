#include "export/Export.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "core/AtomicOutput.hpp"
#include "core/CheckedFile.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "export/Dem.hpp"
#include "export/FormatRegistry.hpp"
#include "export/MissionItems.hpp"
#include "export/Render.hpp"
#include "export/WaypointCeiling.hpp"
#include "export/Writers.hpp"
#include "geo/Gdal.hpp"
#include "geo/HeatRaster.hpp"

namespace fs = std::filesystem;

namespace heatcover::out {
namespace {

std::unique_ptr<DemSampler> open_dem(const ExportOptions& options) {
  if (options.amsl && options.dem_path.empty())
    fail(ExitCode::Usage, "", "--amsl needs --dem FILE (ground elevation raster)");
  if (options.dem_path.empty()) return nullptr;
  return std::make_unique<DemSampler>(options.dem_path);
}

size_t uav_file_count(const ExportFormat& fmt, const RoutesDocument& routes, const UavRoute& u,
                      const ExportOptions& o) {
  return fmt.uav_file_count ? fmt.uav_file_count(routes, u, o) : 1;
}

// The texts of one UAV's files; exactly `count` of them (uav_file_count).
std::vector<std::string> uav_texts(const ExportFormat& fmt, const ExportJob& job, const UavRoute& u, size_t count) {
  std::vector<std::string> texts =
      fmt.uav_files ? fmt.uav_files(job, u) : std::vector<std::string>{fmt.uav_text(job, u)};
  if (texts.size() != count)
    fail(ExitCode::Internal, job.target,
         "the " + fmt.name + " writer made " + std::to_string(texts.size()) + " files, not " + std::to_string(count));
  return texts;
}

}  // namespace

std::string uav_file_stem(const UavRoute& u, int sorties) {
  std::string slug;
  for (unsigned char ch : u.site) {
    if (std::isalnum(ch) && ch < 128)
      slug += static_cast<char>(std::tolower(ch));
    else if (!slug.empty() && slug.back() != '-')
      slug += '-';
    if (slug.size() >= 40) break;
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return "uav" + std::to_string(u.uav) + (sorties > 1 ? "-s" + std::to_string(u.sortie) : std::string()) +
         (slug.empty() ? "" : "-" + slug);
}

void write_text_file(const std::string& path, const std::string& text,
                     const std::string& target) {
  write_file_checked(path, text, target);
}

MissionEnd mission_end_from_name(const std::string& name) {
  const DefaultStage stage("export");
  const std::string n = lower(name);
  if (n == "land") return MissionEnd::Land;
  if (n == "loiter") return MissionEnd::Loiter;
  if (n == "rtl" || n == "return") return MissionEnd::Rtl;
  fail(ExitCode::Usage, "", "--end '" + name + "': expected land, loiter or rtl");
}

const ExportFormat& export_format_from_name(const std::string& name) {
  const DefaultStage stage("export");
  if (const ExportFormat* f = find_export_format(name)) return *f;
  fail(ExitCode::Usage, "", "unknown export format '" + name + "' (formats: " + export_format_list() + ")");
}

const ExportFormat& export_format_from_path(const std::string& path) {
  const DefaultStage stage("export");
  const std::string ext = file_extension(path);
  if (ext.empty())
    fail(ExitCode::Usage, path,
         "cannot tell the format without an extension; use -of " + export_format_list("|"));
  if (const ExportFormat* f = find_export_format(ext)) return *f;
  std::string known;
  for (const auto& f : export_formats()) known += (known.empty() ? "." : ", .") + f.extension();
  fail(ExitCode::Usage, path, "unknown extension ." + ext + " (" + known + "; or -of)");
}

std::vector<std::string> export_routes(const RoutesDocument& routes, const std::string& target,
                                       const ExportOptions& options) {
  const DefaultStage stage("export");
  validate(options);
  geo::init_gdal();
  const ExportFormat& fmt = options.format.empty() ? export_format_from_path(target)
                                                   : export_format_from_name(options.format);
  if (routes.uavs.empty()) fail(ExitCode::Data, "", "the routes hold no UAV");
  if (options.max_waypoints && !fmt.uav_file_count)
    fail(ExitCode::Usage, "",
         "--max-waypoints: " + fmt.name + " files have no waypoint ceiling (it applies to -of dji and litchi)");
  const auto uavs = selected_uavs(routes, options);
  const auto dem = open_dem(options);

  if (!fmt.per_uav) {
    AtomicOutput out(target, options.overwrite);
    fmt.write_file(ExportJob{routes, uavs, target, options, dem.get()}, out.temp_path());
    out.commit();
    return {target};
  }

  // One file per UAV (per consecutive mission with a waypoint ceiling).
  std::vector<size_t> counts;
  size_t total = 0;
  for (const auto* u : uavs) total += counts.emplace_back(uav_file_count(fmt, routes, *u, options));
  std::vector<std::string> targets;
  const fs::path t(target);
  const std::string ext = t.extension().string().empty() ? "." + fmt.extension() : t.extension().string();
  if (target == "-") {
    if (total > 1)
      fail(ExitCode::Usage, "-",
           options.uav == 0 ? "one file per UAV cannot go to stdout; give --uav K or an output file name"
           : uavs.size() > 1 ? "one file per sortie cannot go to stdout; give an output file name"
                             : "the route is split into " + std::to_string(total) + " missions; give an output file name");
    targets.push_back(target);
  } else if (options.uav != 0 && uavs.size() == 1 && counts[0] == 1) {
    targets.push_back(target);  // exactly OUT
  } else if (options.uav != 0 && uavs.size() == 1) {
    for (const auto& n : part_file_names(t.stem().string(), ext.substr(1), counts[0]))
      targets.push_back((t.parent_path() / n).string());
  } else {
    for (size_t i = 0; i < uavs.size(); ++i)
      for (const auto& n :
           part_file_names(t.stem().string() + "-" + uav_file_stem(*uavs[i], routes.sorties), ext.substr(1), counts[i]))
        targets.push_back((t.parent_path() / n).string());
  }
  AtomicOutputSet set(targets, options.overwrite);
  size_t k = 0;
  for (size_t i = 0; i < uavs.size(); ++i)
    for (const auto& text :
         uav_texts(fmt, ExportJob{routes, uavs, targets[k], options, dem.get()}, *uavs[i], counts[i])) {
      write_text_file(set[k].temp_path(), text, targets[k]);
      ++k;
    }
  set.commit();
  return targets;
}

std::vector<std::string> export_all_names(const RoutesDocument& routes, const ExportAllFile& file,
                                          const ExportOptions& options) {
  const ExportFormat& fmt = export_format_from_name(file.format);
  if (!fmt.per_uav) return {file.name};
  std::vector<std::string> names;
  for (const auto& u : routes.uavs)
    for (auto& n : part_file_names(uav_file_stem(u, routes.sorties), fmt.extension(), uav_file_count(fmt, routes, u, options)))
      names.push_back(std::move(n));
  return names;
}

std::vector<std::string> export_all_names(const RoutesDocument& routes, const ExportAllOptions& all) {
  std::vector<std::string> names;
  for (const auto& f : all.files)
    for (auto& n : export_all_names(routes, f, all.export_options)) names.push_back(std::move(n));
  if (all.quicklook && !all.export_options.heat_path.empty()) names.push_back(all.quicklook_name);
  return names;
}

std::vector<std::string> export_all(const RoutesDocument& routes, const std::string& folder,
                                    const ExportAllOptions& all) {
  const DefaultStage stage("export");
  geo::init_gdal();
  ExportOptions options = all.export_options;
  options.uav = 0;
  options.format.clear();
  validate(options);
  if (routes.uavs.empty()) fail(ExitCode::Data, "", "the routes hold no UAV");
  const auto uavs = selected_uavs(routes, options);
  const auto dem = open_dem(options);
  const fs::path dir(folder);
  std::vector<std::string> targets;
  for (const auto& name : export_all_names(routes, all)) targets.push_back((dir / name).string());

  AtomicOutputSet set(targets, options.overwrite);
  size_t k = 0;
  for (const auto& file : all.files) {
    const ExportFormat& fmt = export_format_from_name(file.format);
    if (!fmt.per_uav) {
      fmt.write_file(ExportJob{routes, uavs, targets[k], options, dem.get()}, set[k].temp_path());
      ++k;
      continue;
    }
    for (const auto* u : uavs)
      for (const auto& text : uav_texts(fmt, ExportJob{routes, uavs, targets[k], options, dem.get()}, *u,
                                        uav_file_count(fmt, routes, *u, options))) {
        write_text_file(set[k].temp_path(), text, targets[k]);
        ++k;
      }
  }
  if (k < targets.size()) {
    geo::HeatReadOptions ro;
    RenderOptions rendering;
    const cv::Mat image = render_quicklook_image(geo::read_heat_raster(options.heat_path, ro), &routes, rendering);
    write_png(image, set[k].temp_path(), targets[k]);
  }
  set.commit();
  return targets;
}

}  // namespace heatcover::out
