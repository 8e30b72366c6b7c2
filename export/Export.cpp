#include "export/Export.hpp"

#include <cpl_vsi.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/Text.hpp"
#include "export/Dem.hpp"
#include "export/MissionItems.hpp"
#include "export/Render.hpp"
#include "export/Writers.hpp"
#include "geo/Gdal.hpp"
#include "geo/HeatRaster.hpp"

namespace fs = std::filesystem;

namespace heatcover::out {
namespace {



bool single_file(ExportFormat f) { return f != ExportFormat::Plan && f != ExportFormat::Waypoints; }

// OGR drivers choose their behaviour from the file name (LIBKML makes a folder for a name
// without .kml), so they write into /vsimem/ under the right extension and the bytes are
// then copied to the AtomicOutput's temporary file (which may be a stdout buffer).
template <typename Fn>
void write_through_vsimem(const std::string& ext, const std::string& temp_path, const std::string& target,
                          const std::string& stage, Fn&& write) {
  static int counter = 0;
  const std::string mem = "/vsimem/heatcover-export-" + std::to_string(++counter) + "." + ext;
  struct Cleanup {
    std::string path;
    ~Cleanup() { VSIUnlink(path.c_str()); }
  } cleanup{mem};
  write(mem);
  vsi_l_offset size = 0;
  GByte* data = VSIGetMemFileBuffer(mem.c_str(), &size, FALSE);
  if (!data) fail(ExitCode::Output, stage, target, "the driver wrote nothing");
  write_text_file(temp_path, std::string(reinterpret_cast<const char*>(data), size), stage, target);
}

void write_single(ExportFormat fmt, const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs,
                  const std::string& temp_path, const std::string& target, const ExportOptions& options,
                  const DemSampler* dem) {
  const std::string ext = export_format_extension(fmt);
  write_through_vsimem(ext, temp_path, target, options.stage, [&](const std::string& mem) {
    switch (fmt) {
      case ExportFormat::Kml: write_kml(routes, uavs, mem, target, options, dem); break;
      case ExportFormat::Gpx: write_gpx(routes, uavs, mem, target, options, dem); break;
      case ExportFormat::Gpkg: write_gpkg(routes, uavs, mem, target, options, dem); break;
      default: fail(ExitCode::Internal, options.stage, target, "not a single-file OGR format");
    }
  });
}

std::string ground_station_text(ExportFormat fmt, const UavRoute& u, const RoutesDocument& routes,
                                const ExportOptions& options, const DemSampler* dem) {
  const UavMission m = build_uav_mission(u, routes, options, dem);
  return fmt == ExportFormat::Plan ? qgc_plan_text(m, options.firmware, routes.no_fly) : wpl_text(m);
}

// A filtered copy keeps fleet totals consistent with the UAVs it holds.
RoutesDocument filtered(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs) {
  if (uavs.size() == routes.uavs.size()) return routes;
  RoutesDocument d = routes;
  d.uavs.clear();
  int covered_all = 0, covered = 0;
  for (const auto& u : routes.uavs) covered_all += u.covered_cells;
  d.total_reward = d.total_length_m = 0;
  for (const auto* u : uavs) {
    d.uavs.push_back(*u);
    d.total_reward += u->reward;
    d.total_length_m += u->length_m;
    covered += u->covered_cells;
  }
  d.cover_rate = covered_all > 0 ? routes.cover_rate * covered / covered_all : 0.0;
  return d;
}

std::unique_ptr<DemSampler> open_dem(const ExportOptions& options) {
  if (options.amsl && options.dem_path.empty())
    fail(ExitCode::Usage, options.stage, "", "--amsl needs --dem FILE (ground elevation raster)");
  if (options.dem_path.empty()) return nullptr;
  return std::make_unique<DemSampler>(options.dem_path, options.stage);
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

void write_text_file(const std::string& path, const std::string& text, const std::string& stage,
                     const std::string& target) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) fail(ExitCode::Output, stage, target, "cannot write (disk full or permission denied?)");
}

ExportFormat export_format_from_name(const std::string& name, const std::string& stage) {
  const std::string n = lower(name);
  if (n == "kml" || n == "libkml") return ExportFormat::Kml;
  if (n == "gpx") return ExportFormat::Gpx;
  if (n == "plan" || n == "qgc" || n == "qgroundcontrol") return ExportFormat::Plan;
  if (n == "waypoints" || n == "wpl" || n == "qgc-wpl" || n == "mission-planner") return ExportFormat::Waypoints;
  if (n == "gpkg" || n == "geopackage") return ExportFormat::Gpkg;
  if (n == "geojson" || n == "json") return ExportFormat::GeoJson;
  fail(ExitCode::Usage, stage, "",
       "unknown export format '" + name + "' (formats: kml, gpx, plan, waypoints, gpkg, geojson)");
}

MissionEnd mission_end_from_name(const std::string& name, const std::string& stage) {
  const std::string n = lower(name);
  if (n == "land") return MissionEnd::Land;
  if (n == "loiter") return MissionEnd::Loiter;
  if (n == "rtl" || n == "return") return MissionEnd::Rtl;
  fail(ExitCode::Usage, stage, "", "--end '" + name + "': expected land, loiter or rtl");
}

ExportFormat export_format_from_path(const std::string& path, const std::string& stage) {
  const std::string ext = file_extension(path);
  if (ext.empty())
    fail(ExitCode::Usage, stage, path,
         "cannot tell the format without an extension; use -of kml|gpx|plan|waypoints|gpkg|geojson");
  try {
    return export_format_from_name(ext, stage);
  } catch (const Error&) {
    fail(ExitCode::Usage, stage, path,
         "unknown extension ." + ext + " (.kml, .gpx, .plan, .waypoints, .gpkg, .geojson; or -of)");
  }
}

const char* export_format_extension(ExportFormat f) {
  switch (f) {
    case ExportFormat::Kml: return "kml";
    case ExportFormat::Gpx: return "gpx";
    case ExportFormat::Plan: return "plan";
    case ExportFormat::Waypoints: return "waypoints";
    case ExportFormat::Gpkg: return "gpkg";
    case ExportFormat::GeoJson: return "geojson";
  }
  return "";
}

std::vector<std::string> export_routes(const RoutesDocument& routes, const std::string& target,
                                       const ExportOptions& options) {
  validate(options);
  geo::init_gdal();
  const ExportFormat fmt = options.format ? *options.format : export_format_from_path(target, options.stage);
  if (routes.uavs.empty()) fail(ExitCode::Data, options.stage, "", "the routes hold no UAV");
  const auto uavs = selected_uavs(routes, options);
  const auto dem = open_dem(options);

  if (fmt == ExportFormat::GeoJson) {
    RoutesWriteOptions wo;
    wo.stage = options.stage;
    wo.overwrite = options.overwrite;
    write_routes_geojson(filtered(routes, uavs), target, wo);
    return {target};
  }
  if (single_file(fmt)) {
    AtomicOutput out(target, options.overwrite, options.stage);
    write_single(fmt, routes, uavs, out.temp_path(), target, options, dem.get());
    out.commit();
    return {target};
  }

  // .plan / .waypoints: one file per UAV.
  std::vector<std::string> targets;
  if (options.uav != 0 && uavs.size() == 1) {
    targets.push_back(target);
  } else {
    if (target == "-" && uavs.size() > 1)
      fail(ExitCode::Usage, options.stage, "-",
           options.uav != 0 ? "one file per sortie cannot go to stdout; give an output file name"
                            : "one file per UAV cannot go to stdout; give --uav K or an output file name");
    if (target == "-") {
      targets.push_back(target);
    } else {
      const fs::path t(target);
      const std::string ext = t.extension().string().empty() ? std::string(".") + export_format_extension(fmt)
                                                             : t.extension().string();
      for (const auto* u : uavs)
        targets.push_back((t.parent_path() / (t.stem().string() + "-" + uav_file_stem(*u, routes.sorties) + ext)).string());
    }
  }
  AtomicOutputSet set(targets, options.overwrite, options.stage);
  for (size_t i = 0; i < uavs.size(); ++i)
    write_text_file(set[i].temp_path(), ground_station_text(fmt, *uavs[i], routes, options, dem.get()),
                    options.stage, targets[i]);
  set.commit();
  return targets;
}

std::vector<std::string> export_all(const RoutesDocument& routes, const std::string& folder,
                                    const ExportAllOptions& all) {
  geo::init_gdal();
  ExportOptions options = all.export_options;
  options.uav = 0;
  options.format.reset();
  validate(options);
  if (routes.uavs.empty()) fail(ExitCode::Data, options.stage, "", "the routes hold no UAV");
  const auto uavs = selected_uavs(routes, options);
  const auto dem = open_dem(options);
  const fs::path dir(folder);
  std::vector<std::string> targets{(dir / "routes.kml").string()};
  for (const auto* u : uavs) targets.push_back((dir / (uav_file_stem(*u, routes.sorties) + ".plan")).string());
  for (const auto* u : uavs) targets.push_back((dir / (uav_file_stem(*u, routes.sorties) + ".waypoints")).string());
  const bool quicklook = all.quicklook && !options.heat_path.empty();
  if (quicklook) targets.push_back((dir / "quicklook.png").string());

  AtomicOutputSet set(targets, options.overwrite, options.stage);
  write_single(ExportFormat::Kml, routes, uavs, set[0].temp_path(), targets[0], options, dem.get());
  size_t k = 1;
  for (const auto* u : uavs) {
    write_text_file(set[k].temp_path(), ground_station_text(ExportFormat::Plan, *u, routes, options, dem.get()),
                    options.stage, targets[k]);
    ++k;
  }
  for (const auto* u : uavs) {
    write_text_file(set[k].temp_path(),
                    ground_station_text(ExportFormat::Waypoints, *u, routes, options, dem.get()), options.stage,
                    targets[k]);
    ++k;
  }
  if (quicklook) {
    geo::HeatReadOptions ro;
    ro.stage = options.stage;
    RenderOptions rendering;
    rendering.stage = options.stage;
    const cv::Mat image = render_quicklook_image(geo::read_heat_raster(options.heat_path, ro), &routes, rendering);
    write_png(image, set[k].temp_path(), targets[k], options.stage);
  }
  set.commit();
  return targets;
}

}  // namespace heatcover::out
