#include "pipeline/StageOptions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Threads.hpp"
#include "core/Units.hpp"
#include "geo/MissionVectors.hpp"
#include "pipeline/PlanDetection.hpp"
#include "pipeline/VehicleProfileFile.hpp"
#include "pipeline/WindAndLaunch.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::cli {

plan::FleetOrder order_option(const std::string& s) {
  if (s == "round-robin") return plan::FleetOrder::RoundRobin;
  if (s == "sequential") return plan::FleetOrder::Sequential;
  fail(ExitCode::Usage, "", "--order '" + s + "': expected round-robin or sequential");
}

void add_seed_option(po::options_description& desc, uint64_t& seed, const char* help) {
  desc.add_options()("seed", po::value(&seed)->default_value(seed), help);
}

void add_order_option(po::options_description& desc, std::string& order) {
  desc.add_options()("order", po::value(&order), "fleet order: sequential (default: each UAV in turn plans its whole route) or round-robin (one step each in turn)");
}

void add_time_limit_option(po::options_description& desc, std::string& time_limit, const char* help) {
  desc.add_options()("time-limit", po::value(&time_limit), help);
}

void add_iterations_option(po::options_description& desc, long& iterations, const char* help) {
  desc.add_options()("iterations", po::value(&iterations), help);
}

void add_exchange_every_option(po::options_description& desc, long& exchange_every) {
  desc.add_options()("exchange-every", po::value(&exchange_every), "parallel search: independent workers exchanging their best plan every N iterations (tuning; TOP instances always search this way, default 200) instead of parallel proposals inside one search (the default on grids)");
}

void add_svrec_options(po::options_description& desc, plan::PlannerOptions& planner) {
  desc.add_options()
      ("r-th", po::value(&planner.r_th)->default_value(planner.r_th), "SVReC skip threshold r_th")
      ("box", po::value(&planner.box)->default_value(planner.box), "SVReC VwRR box side in cells (odd)");
}

void finish_search_options(plan::PlannerOptions& planner, const po::variables_map& vm, const std::string& time_limit,
                           long iterations) {
  try {
    planner.time_limit_s = parse_duration_s(time_limit, "time-limit");
  } catch (const Error& e) {
    fail(ExitCode::Usage, "", e.message());
  }
  if (vm.count("iterations")) {
    // Any negative count is refused by plan::validate, as written.
    planner.max_iterations = iterations < 0 ? -2 : iterations;
    // --iterations alone: a fixed amount of work, the same plan on every machine.
    if (!vm.count("time-limit")) planner.time_limit_s = 0;
  }
}

void add_algorithm_option(po::options_description& desc, po::value_semantic* value, const std::string& help) {
  desc.add_options()("algorithm", value, help.c_str());
}

void add_return_option(po::options_description& desc, bool& value, const char* help) {
  desc.add_options()("return", po::bool_switch(&value), help);
}

void add_trials_option(po::options_description& desc, int& trials, const char* help) {
  desc.add_options()("trials", po::value(&trials)->default_value(trials), help);
}

void add_map_options(po::options_description& desc, std::string& sizes, std::string& kinds, const char* sizes_help,
                     const char* kinds_help) {
  desc.add_options()
      ("sizes", po::value(&sizes)->default_value(sizes), sizes_help)
      ("kinds", po::value(&kinds)->default_value(kinds), kinds_help);
}

void add_classify_options(po::options_description& desc, ClassifyCli& c, StageScope scope) {
  classify::ClassifyOptions& o = c.options;
  if (scope == StageScope::Command) {
    desc.add_options()
        ("image", po::value(&o.image), "input raster (GeoTIFF or anything GDAL reads)")
        ("output,o", po::value(&o.output), "heat raster (GeoTIFF, one pixel per cell; - = stdout, streamable)")
        ("save-model", po::value(&o.model_out), "save the trained model (OpenCV FileStorage: .yml, or .json)")
        ("report", po::value(&o.report), "write REPORT.json: labelled cells per class, cross-validated accuracy, confusion matrix, C, gamma")
        ("suggest", po::value(&o.suggest), "choose N cells to label next (a second place of a class labelled in one region only first, then unknown, then least confident, spread over the scene)")
        ("suggest-out", po::value(&o.suggest_out), "write the --suggest cells: polygons in the labels' CRS with an empty 'class' to fill, predicted, confidence, unknown, reason")
        ("probabilities", po::value(&o.probabilities), "write FILE.tif: one Float32 band per model class, its calibrated probability (band descriptions = class names)")
        ("classes-out", po::value(&o.classes_out), "write the cells with class, heat, reward, labelled (.gpkg, .geojson, ...; -of sets the format)")
        ("cells", po::value(&o.cells), "reuse the cell grid written by heatcover tile (default: tile IMAGE here)");
    // run's --seed is plan's (the start cells and the optimiser); the folds keep their default.
    add_seed_option(desc, o.svm.seed, "seed of the fold assignment");
  }
  desc.add_options()
      ("labels", po::value(&c.labels)->composing(), "hand labels: points or polygons in any OGR vector format and CRS; repeat to merge several files")
      ("class-field", po::value(&o.label_options.class_field)->default_value("class"), "label field holding the class name")
      ("class-map", po::value(&o.label_options.class_map), "MAP.csv (field,value,class rules, first match wins, * = any value) giving the class from the labels' attributes, e.g. OSM building=* -> building; replaces --class-field")
      ("labels-layer", po::value(&o.label_options.layer), "layer of LABELS to read (default: the first)")
      ("footprints", po::bool_switch(&c.footprints), "LABELS are building footprints: a cell covered by buildings for at least --footprint-min-share takes their area-weighted grade (docs/damage.md)")
      ("footprint-min-share", po::value(&o.label_options.footprints.min_share)->default_value(o.label_options.footprints.min_share, "0.1"), "share of a cell the footprints must cover to label it (implies --footprints)")
      ("open-class", po::value(&o.label_options.footprints.open_class), "class of the cells with no footprint inside the footprints' extent (implies --footprints)")
      ("before", po::value(&o.before), "pre-event image of the same place (same bands and pixel size): change features per cell (docs/damage.md)")
      ("model", po::value(&o.model_in), "classify with a model saved by --save-model (no labels needed)")
      ("profile", po::value(&o.profile)->default_value("fire"), "class -> heat: fire, flood, earthquake, damage or a class,heat CSV file")
      ("min-valid", po::value(&o.min_valid_fraction)->default_value(0.5), "cells with a smaller share of valid pixels get no-data")
      ("folds", po::value(&o.svm.folds)->default_value(5), "k of the k-fold cross-validation that chooses C and gamma")
      ("cv-cells", po::bool_switch(&c.cv_cells), "choose C and gamma with folds of single cells instead of whole labelled regions")
      ("cv-block", po::value(&o.svm.block_cells)->default_value(o.svm.block_cells), "cross-validation folds made of blocks of N x N cells (0 = whole labelled regions, or single cells with --cv-cells)")
      ("no-context", po::bool_switch(&c.no_context), "do not append the neighbour-cell features")
      ("no-window", po::bool_switch(&c.no_window), "do not append the 3 x 3-cell window shape features");
  add_max_pixels_option(desc, o.features.max_pixels_per_cell, PixelsFor::Features);
  desc.add_options()
      ("no-balance", po::bool_switch(&c.no_balance), "do not weight classes by inverse frequency")
      ("no-pair-weights", po::bool_switch(&c.no_pair_weights), "train each pair's SVM on the standardised features as they are, not scaled by their Fisher scores on the pair's two classes")
      ("forest-weight", po::value(&o.forest.weight)->default_value(o.forest.weight), "share of a random forest in the class probabilities, averaged with the calibrated SVMs' (0 = SVMs alone)")
      ("forest-trees", po::value(&o.forest.trees)->default_value(o.forest.trees), "trees of that random forest")
      ("neighbour-weight", po::value(&o.neighbour_weight)->default_value(o.neighbour_weight), "average each cell's class probabilities with its 8 neighbours' by this weight before the confidence map (0 = none)")
      ("heat-from", po::value(&c.heat_from)->default_value("argmax"), "heat of a predicted cell: argmax (heat of the most probable class) or expected (sum of p(class) x heat(class))")
      ("unknown-heat", po::value(&o.unknown_heat)->default_value(o.unknown_heat), "heat of cells whose features no label resembles (class 'unknown')")
      ("no-unknown", po::bool_switch(&c.no_unknown), "do not flag unseen terrain as 'unknown' (every cell gets its most probable class)")
      ("cnn", po::value(&o.cnn_model), "ONNX network whose output is appended to the features (OpenCV DNN)")
      ("cnn-size", po::value(&o.cnn_input_size)->default_value(224), "input side of the --cnn network in pixels")
      ("landcover", po::value(&o.landcover), "heat from a land-cover raster instead of IMAGE (no training)")
      ("table", po::value(&o.table)->default_value("worldcover"), "land-cover code -> heat: worldcover or a code,heat[,name] CSV file")
      ("reduce", po::value(&c.reduce), "land-cover codes in a cell -> heat: majority (default), mean (of heats) or max");
  // The grid IMAGE is tiled on (classify tiles it here unless --cells is given).
  TileScope tile;
  tile.max_pixels = false;
  add_tile_options(desc, c.tile, tile);
}

void finish_classify_options(ClassifyCli& c, const po::variables_map& vm, const CommonOptions& common) {
  classify::ClassifyOptions& o = c.options;
  geo::PixelReadOptions read;
  finish_tile_options(c.tile, vm, o.grid, read, &o.threads);
  o.src_nodata = read.src_nodata;
  if (!c.reduce.empty()) o.landcover_options.reduce = classify::parse_reduce(c.reduce);
  o.features.context = !c.no_context;
  o.features.window = !c.no_window;
  o.svm.region_folds = !c.cv_cells;
  o.svm.balance_classes = !c.no_balance;
  o.svm.pair_weights = !c.no_pair_weights;
  o.flag_unknown = !c.no_unknown;
  o.label_options.footprints.enabled = c.footprints || !vm["footprint-min-share"].defaulted() ||
                                       !o.label_options.footprints.open_class.empty();
  if (!c.labels.empty()) {
    o.labels = c.labels[0];
    o.more_labels.assign(c.labels.begin() + 1, c.labels.end());
  }
  if (c.heat_from == "argmax") o.heat_from = classify::ClassifyOptions::HeatFrom::Argmax;
  else if (c.heat_from == "expected") o.heat_from = classify::ClassifyOptions::HeatFrom::Expected;
  else fail(ExitCode::Usage, "", "--heat-from '" + c.heat_from + "': expected argmax or expected");
  o.classes_format = common.output_format;
  o.creation_options = common.creation_options;
  o.overwrite = common.overwrite;
}

void add_plan_options(po::options_description& desc, PlanCli& p, StageScope scope) {
  pipeline::PlanOptions& opt = p.options;
  if (scope == StageScope::Command) {
    desc.add_options()
        ("input", po::value(&opt.heat_path), "heat raster (GeoTIFF, one pixel per cell, heat in [0,1]); - = stdin");
  }
  desc.add_options()
      ("uavs", po::value(&opt.uavs), "number of UAVs (default: 1, or the count of repeated --launch/--start-cell/--endurance)")
      ("endurance", po::value(&p.endurance)->composing(), "per-UAV budget: a length (10.8km) or a flight time (25min); once for all, or once per UAV")
      ("launch", po::value(&p.launch)->composing(), "launch point lon,lat (WGS84); once for all, or once per UAV")
      ("launch-file", po::value(&p.launch_file), "launch sites: points in any OGR format and CRS, optional integer field 'uavs'")
      ("start-cell", po::value(&p.start_cell)->composing(), "start cell row,col; once for all, or once per UAV");
  add_algorithm_option(desc, po::value(&opt.algorithm)->default_value(opt.algorithm),
                       "planner: " + plan::planner_list() + " (plan --help describes each)");
  add_seed_option(desc, opt.seed, "seed for random start cells and the optimiser");
  add_flight_options(desc, p.flight, FlightFor::Plan);
  desc.add_options()
      ("vehicle", po::value(&p.vehicle), "flight-time model: a vehicle profile FILE (INI or JSON), quadcopter (default) or paper (length / speed + hover)");
  add_svrec_options(desc, opt.planner);
  add_order_option(desc, p.order);
  add_return_option(desc, p.with_return, "every UAV returns to its launch cell, the way back counted (the default)");
  desc.add_options()
      ("no-return", po::bool_switch(&p.no_return), "open routes (the paper's): the way home is not budgeted; ground-station files then end with --end land or loiter")
      ("max-range", po::value(&p.max_range), "radio range / line of sight: no waypoint farther than this from its UAV's launch (e.g. 1.5km)")
      ("altitude-step", po::value(&p.altitude_step), "UAVs sharing a launch fly on layers: the k-th (from 0) at --altitude + k x this (e.g. 5m)")
      ("stagger", po::value(&p.stagger), "UAVs sharing a launch take off one after the other, this far apart (e.g. 30s); take-offs are delayed so that their arrivals there are this far apart too")
      ("wind", po::value(&p.wind), "plan in a steady wind: SPEED@FROM (meteorological, where it blows from: 8m/s@270deg, 15kn@NW); SPEED alone plans each route for its worst direction")
      ("min-separation", po::value(&p.min_separation), "refuse (exit 6) a plan where two UAVs on one altitude layer come closer than this at the same time (e.g. 20m)")
      ("camera-hfov", po::value(&p.camera_hfov), "camera horizontal field of view (e.g. 84deg): warns when the footprint at --altitude is smaller than a cell")
      ("camera-vfov", po::value(&p.camera_vfov), "camera vertical field of view (e.g. 62deg)")
      ("sorties", po::value(&opt.sorties), "sorties per UAV (default 1): each a closed route from the launch within --endurance, planned together (return implied)")
      ("turnaround", po::value(&p.turnaround), "time on the ground between two sorties of a UAV (battery swap, e.g. 5min; default 0)")
      ("reserve", po::value(&p.reserve), "kept back from every endurance: a share (20%), a length (1km) or a flight time (3min); default 0");
  add_time_limit_option(desc, p.time_limit, "time limit for anytime optimisers (default 2s)");
  add_iterations_option(desc, p.iterations, "optimiser iterations (reproducible runs; default: until --time-limit)");
  desc.add_options()
      ("no-fly", po::value(&opt.no_fly_path), "no-fly zones: polygons in any OGR format and CRS (no waypoint or segment inside)")
      ("record", po::value(&p.record), "append the mission to this SQLite mission record (created if absent)")
      ("covered", po::value(&opt.covered_sources)->composing(),
       "cells searched before earn nothing (flown over as transits): a mission record (RECORD.gpkg or RECORD.gpkg:ID,ID), "
       "routes.geojson, or a flown track (GPX, KML, CSV of lon/lat, any OGR lines); @T after a record or routes keeps the "
       "waypoints reached by T (routes.geojson@12min); repeatable")
      ("footprint", po::value(&p.footprint), "with --covered tracks: width of the camera's ground swath centred on the track (default the cell size)")
      ("resume", po::value(&opt.resume_path),
       "re-plan in flight: POSITIONS (OGR points or CSV lon,lat with uav, optional endurance_left, sortie); listed UAVs start "
       "there with what they have left and return to their launch, the others are dropped");
  desc.add_options()
      ("pod", po::value(&p.pod), "probability that one pass over a cell detects (0 < P <= 1): plan for the expected reward found E (docs/detection.md)")
      ("sweep-width", po::value(&p.sweep_width),
       "effective sweep width: one (30m), per class of the heat raster (building=20m,tree=6m; the others their default), "
       "auto (the defaults per class) or a CSV file of class,width; POD per pass = 1 - exp(-W / cell size)")
      ("subject", po::value(&p.subject), "many (default: expected reward found) or one (a single lost person: POS too)");
  // run declares --threads once, with the tile options, for every stage.
  if (scope == StageScope::Command) add_threads_option(desc, p.threads);
}

namespace {

// --pod, --sweep-width, --subject into options.detection.
void finish_detection_options(PlanCli& p) {
  plan::DetectionModel& d = p.options.detection;
  if (!p.pod.empty() && !p.sweep_width.empty()) fail(ExitCode::Usage, "", "give --pod or --sweep-width, not both");
  if (!p.pod.empty()) {
    d.kind = plan::DetectionModel::Kind::Pod;
    d.pod = parse_number(p.pod, "pod");
  }
  if (!p.sweep_width.empty()) {
    const std::string& t = p.sweep_width;
    if (t.find('=') == std::string::npos && t != "auto" && std::filesystem::is_regular_file(t)) {
      std::ifstream in(t, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      if (!in.good() && !in.eof()) fail(ExitCode::Input, t, "cannot read the --sweep-width file");
      plan::parse_sweep_width_csv(text.str(), t, d);
    } else {
      plan::parse_sweep_width(t, d);
    }
  }
  if (!p.subject.empty()) {
    if (p.subject != "many" && p.subject != "one")
      fail(ExitCode::Usage, "", "--subject '" + p.subject + "': expected many or one");
    d.one_subject = p.subject == "one";
    if (d.kind == plan::DetectionModel::Kind::None) d.kind = plan::DetectionModel::Kind::Pod, d.pod = 1;
  }
}

}  // namespace

void finish_plan_options(PlanCli& p, const po::variables_map& vm) {
  pipeline::PlanOptions& opt = p.options;
  for (const auto& e : p.endurance) opt.endurance.push_back(parse_budget(e, "endurance"));
  for (const auto& l : p.launch) opt.launch_lonlat.push_back(parse_lonlat(l, "launch"));
  for (const auto& s : p.start_cell) opt.start_cells.push_back(parse_rowcol(s, "start-cell"));
  if (!p.launch_file.empty()) {
    // One launch point per UAV from the file (a site's `uavs` field repeats it).
    if (!p.launch.empty()) fail(ExitCode::Usage, "", "give --launch or --launch-file, not both");
    const auto sites = geo::read_launch_file(p.launch_file);
    opt.launch_lonlat = geo::launch_points_per_uav(sites);
    for (const auto& s : sites)
      for (int i = 0; i < s.uavs; ++i) opt.launch_site_names.push_back(s.name);
  }
  if (!vm.count("uavs")) {
    size_t n = 1;
    for (size_t k : {p.endurance.size(), opt.launch_lonlat.size(), p.start_cell.size()}) n = std::max(n, k);
    opt.uavs = int(n);
  }
  if (p.with_return && p.no_return) fail(ExitCode::Usage, "", "give --return or --no-return, not both");
  opt.return_to_launch = !p.no_return;
  opt.reserve = pipeline::parse_reserve(p.reserve);
  auto angle = [&](const std::string& text, const char* option) {
    std::string t = text;
    if (t.size() > 3 && t.compare(t.size() - 3, 3, "deg") == 0) t.erase(t.size() - 3);
    double v = 0;
    try {
      v = parse_number(t, option);
    } catch (const Error&) {
      fail(ExitCode::Usage, "", std::string("--") + option + " '" + text + "': expected degrees, like 84deg");
    }
    // 0 is the library's "not given": a zero angle is out of range too.
    return v > 0 ? v : 180.0;
  };
  if (!p.camera_hfov.empty()) opt.camera_hfov_deg = angle(p.camera_hfov, "camera-hfov");
  if (!p.camera_vfov.empty()) opt.camera_vfov_deg = angle(p.camera_vfov, "camera-vfov");
  opt.turnaround_s = parse_duration_s(p.turnaround, "turnaround");
  if (vm.count("turnaround") && opt.sorties == 1 && opt.turnaround_s > 0)
    log_warning("--turnaround applies between sorties: it has no effect without --sorties 2 or more");
  if (!p.altitude_step.empty()) opt.altitude_step_m = parse_length_m(p.altitude_step, "altitude-step");
  if (!p.stagger.empty()) opt.stagger_s = parse_duration_s(p.stagger, "stagger");
  if (vm.count("wind")) opt.wind = plan::parse_wind(p.wind);
  if (!p.min_separation.empty()) opt.min_separation_m = parse_length_m(p.min_separation, "min-separation");
  if (!p.max_range.empty()) {
    opt.max_range_m = parse_length_m(p.max_range, "max-range");
    // 0 is the library's "no limit": a zero range is refused as written.
    if (!(opt.max_range_m > 0)) opt.max_range_m = -1;
  }
  opt.altitude_m = parse_length_m(p.flight.altitude.empty() ? "40m" : p.flight.altitude, "altitude");
  if (!p.footprint.empty()) {
    opt.footprint_m = parse_length_m(p.footprint, "footprint");
    // 0 is the library's "the cell size": a zero footprint is refused as written.
    if (!(opt.footprint_m > 0)) opt.footprint_m = -1;
  }
  if (!p.vehicle.empty()) opt.vehicle = pipeline::read_vehicle_profile(p.vehicle);
  opt.speed_mps = !p.flight.speed.empty() ? parse_speed_mps(p.flight.speed, "speed") : opt.vehicle.cruise_speed_mps;
  opt.hover_s = !p.flight.hover.empty() ? parse_duration_s(p.flight.hover, "hover") : opt.vehicle.hover_s;
  // The profile's turn speed cannot exceed the cruise speed set here.
  opt.vehicle.cruise_speed_mps = opt.speed_mps;
  opt.vehicle.hover_s = opt.hover_s;
  finish_detection_options(p);
  opt.planner.order = order_option(p.order);
  finish_search_options(opt.planner, vm, p.time_limit, p.iterations);
  opt.planner.seed = opt.seed;
  // Whichever option group declared --threads (run shares it with other stages).
  const std::string* threads = vm.count("threads") ? boost::any_cast<std::string>(&vm["threads"].value()) : nullptr;
  if (threads && threads->empty()) fail(ExitCode::Usage, "", "--threads '': expected a number of threads or ALL_CPUS");
  opt.planner.threads = parse_threads(threads ? *threads : p.threads);
}

std::vector<std::string> plan_summary_lines(const pipeline::PlannedMission& m) {
  std::vector<std::string> lines;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s, %zu UAV%s: R = %.1f (%.1f%% of the bound %.1f), sigma = %.1f%% (%d of %d cells), length = %s",
                m.plan.algorithm.c_str(), size_t(m.uav_count), m.uav_count == 1 ? "" : "s",
                m.metrics.total_reward, 100 * m.metrics.bound_ratio, m.metrics.upper_bound,
                100 * m.metrics.cover_rate, m.metrics.covered_cells, m.graph.vertex_count(),
                format_length(m.metrics.total_length_m).c_str());
  lines.emplace_back(buf);
  {
    // How the budget was made honest: the way home and the reserve.
    const auto& r = m.routes;
    std::string reserve;
    if (!r.uavs.empty() && r.uavs[0].reserve_m > 0) reserve = format_length(r.uavs[0].reserve_m);
    if (!r.uavs.empty() && r.uavs[0].reserve_s > 0) reserve = format_duration(r.uavs[0].reserve_s);
    lines.emplace_back(std::string(r.return_to_launch ? "every route ends at its launch, the way back budgeted"
                                                      : "open routes (--no-return): the way home is not budgeted") +
                       "; reserve " + (reserve.empty() ? "none" : reserve + " of every endurance") +
                       "; flight times from the " + (r.vehicle.empty() ? std::string("paper") : r.vehicle) +
                       " vehicle model");
    char sep[200];
    if (m.separation.shared_layer && std::isfinite(m.separation.min_m))
      std::snprintf(sep, sizeof sep, "minimum separation on one altitude layer: %.1f m (%s and %s at t = %.0f s)",
                    m.separation.min_m, pipeline::vehicle_label(m, size_t(m.separation.a)).c_str(),
                    pipeline::vehicle_label(m, size_t(m.separation.b)).c_str(), m.separation.time_s);
    else if (m.separation.shared_layer)
      std::snprintf(sep, sizeof sep, "minimum separation on one altitude layer: more than 10 km");
    else
      std::snprintf(sep, sizeof sep, "minimum separation: no two UAVs on one altitude layer at the same time");
    lines.emplace_back(sep);
    if (const std::string w = pipeline::wind_summary_line(m); !w.empty()) lines.push_back(w);
  }
  if (m.routes.sorties > 1) {
    const auto& r = m.routes;
    std::string by_sortie, by_time;
    auto format_number = [](double x, int) {
      char b[32];
      std::snprintf(b, sizeof b, "%.1f", x);
      return std::string(b);
    };
    for (double x : r.reward_by_sortie) by_sortie += (by_sortie.empty() ? "" : " / ") + format_number(x, 1);
    for (double x : r.reward_by_time) by_time += (by_time.empty() ? "" : " / ") + format_number(x, 1);
    lines.emplace_back(std::to_string(r.sorties) + " sorties per UAV, turnaround " + format_duration(r.turnaround_s) +
                       ": R by sortie " + by_sortie + "; R by 25/50/75/100% of the day (" + format_duration(r.day_s) +
                       " from the first take-off) " + by_time);
  }
  for (const auto& c : m.covered_from)
    lines.push_back("covered before (" + c.kind + "): " + c.source + ": " + std::to_string(c.cells) + " cells");
  if (!m.covered_from.empty())
    lines.push_back("covered before, all sources: " + std::to_string(m.precovered_cells) +
                    " cells with heat taken as searched (reward 0, flown over as transits)");
  for (const auto& line : pipeline::detection_summary_lines(m)) lines.push_back(line);
  for (size_t u = 0; u < m.fleet.uavs.size(); ++u) {
    const auto& um = m.metrics.uavs[u];
    const double farthest = u < m.routes.uavs.size() ? m.routes.uavs[u].farthest_m : 0;
    std::snprintf(buf, sizeof buf, "%s: start row %d col %d, R = %.1f, %d cells, %s, %s, farthest %s from launch",
                  pipeline::vehicle_label(m, u).c_str(), m.fleet.uavs[u].start.row, m.fleet.uavs[u].start.col, um.reward, um.covered_cells,
                  format_length(um.length_m).c_str(), format_duration(um.duration_s).c_str(),
                  format_length(farthest).c_str());
    std::string line = buf;
    const auto& uav = m.fleet.uavs[u];
    if (uav.layer_m != 0) line += ", at " + format_length(uav.budget.altitude_m);
    if (uav.start_s != 0) line += ", take-off at +" + format_duration(uav.start_s);
    line += pipeline::wind_vehicle_text(m, u);
    lines.emplace_back(line);
  }
  for (const auto& l : pipeline::landing_order_lines(m)) lines.push_back(l);
  return lines;
}

}  // namespace heatcover::cli
