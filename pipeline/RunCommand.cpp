// heatcover run IMAGE --labels LABELS -o DIR: tile, classify, plan and export in one
// process (pipeline/RunMission.hpp), with the options of every stage.
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/RunMission.hpp"
#include "pipeline/RunOutputs.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {

int run_command(int argc, char** argv) {
  CommonOptions common;
  ClassifyCli c;
  PlanCli p;
  pipeline::RunOptions o;
  std::string firmware = "ardupilot", end;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&o.image), "input raster (GeoTIFF or anything GDAL reads)")
      ("output,o", po::value(&o.output_dir), "output folder (created; its files are replaced only with --overwrite)");
  po::options_description classify_desc("Classify");
  add_classify_options(classify_desc, c, StageScope::Run);
  po::options_description plan_desc("Plan");
  add_plan_options(plan_desc, p, StageScope::Run);
  po::options_description export_desc("Export");
  export_desc.add_options()
      ("firmware", po::value(&firmware), "autopilot of the .plan files: ardupilot (default) or px4")
      ("amsl", po::bool_switch(&o.export_options.amsl), "terrain-following absolute altitudes: DEM elevation + --altitude (needs --dem)")
      ("dem", po::value(&o.export_options.dem_path), "ground elevation raster (any GDAL raster, metres)")
      ("camera", po::bool_switch(&o.export_options.camera_trigger), "take one image (MAV_CMD_IMAGE_START_CAPTURE) at the launch and every covered cell")
      ("end", po::value(&end), "after the last waypoint: rtl (default with the return), land (default with --no-return) or loiter");
  desc.add(classify_desc).add(plan_desc).add(export_desc);
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("image", 1);
  const ParsedArgs args = parse("run", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("run", "IMAGE (--labels LABELS | --model MODEL | --landcover LC.tif) -o DIR [options]",
               "Tiles IMAGE into cells, classifies them into heat, plans the fleet's routes and exports\n"
               "them, all into DIR:\n" +
                   pipeline::run_outputs_help() +
                   "uav<K>-<site>.plan when the launch file names the site, uav<K>-s<S>.plan with --sorties;\n"
                   "--record FILE appends the mission to another record too.",
               desc);
    return 0;
  }
  finish_classify_options(c, args.vm, common, "run");
  finish_plan_options(p, args.vm, "run");
  o.classify = c.options;
  o.plan = p.options;
  o.launch_file = p.launch_file;
  if (!p.record.empty()) o.records.push_back(p.record);
  if (firmware == "px4")
    o.export_options.firmware = out::Firmware::Px4;
  else if (firmware != "ardupilot")
    fail(ExitCode::Usage, "run", "", "--firmware '" + firmware + "': expected ardupilot or px4");
  if (!end.empty()) o.export_options.end = out::mission_end_from_name(end, "run");
  // Refused before any work: an unbudgeted return home.
  if (o.export_options.end == out::MissionEnd::Rtl && !o.plan.return_to_launch)
    fail(ExitCode::Usage, "run", "", "--end rtl with --no-return: the way home would not be budgeted; use --end land or --end loiter");
  if (o.export_options.amsl && o.export_options.dem_path.empty())
    fail(ExitCode::Usage, "run", "", "--amsl needs --dem FILE");
  o.overwrite = common.overwrite;
  // Every file of DIR has its fixed format (its name says which): -of would be dropped.
  if (!common.output_format.empty())
    fail(ExitCode::Usage, "run", "", "-of '" + common.output_format +
         "': run writes each output in its own fixed format (see heatcover run --help); "
         "use the stage commands to write other formats");

  const pipeline::RunResult r = pipeline::run_mission(o, make_progress(common));
  const auto& cls = r.classification;
  log_info("run", std::to_string(r.mission.graph.vertex_count()) + " cells with data in a " +
                      std::to_string(r.mission.heat.grid.rows) + " x " +
                      std::to_string(r.mission.heat.grid.cols) + " grid of " +
                      format_length(r.mission.heat.grid.cell_size_m) + " cells");
  std::string classes;
  for (size_t k = 0; k < cls.model_classes.size() && k < cls.predicted_per_class.size(); ++k)
    classes += (classes.empty() ? "" : ", ") + cls.model_classes[k] + " " +
               std::to_string(cls.predicted_per_class[k]);
  if (!classes.empty()) log_info("run", "classes: " + classes);
  for (const auto& line : plan_summary_lines(r.mission)) log_info("run", line);
  log_info("run", "mission " + std::to_string(r.mission_id) + " recorded; outputs in " + o.output_dir + ": " +
                      r.files_summary);
  return 0;
}

}  // namespace heatcover::cli
