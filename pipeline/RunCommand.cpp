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
  ExportCli e;
  pipeline::RunOptions o;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&o.image), "input raster (GeoTIFF or anything GDAL reads)")
      ("output,o", po::value(&o.output_dir), "output folder (created; its files are replaced only with --overwrite)");
  // Every option of every stage run runs, by stage; the per-stage inputs and outputs are
  // the files of DIR (tile's -o, classify's -o and --report, plan's HEAT and -o, export's
  // ROUTES, -o and --heat), export's --uav does not apply (DIR holds every UAV) and
  // --altitude, --speed, --hover are plan's (export writes what the routes say).
  po::options_description classify_desc("Tile and classify");
  add_classify_options(classify_desc, c, StageScope::Run);
  po::options_description plan_desc("Plan");
  add_plan_options(plan_desc, p, StageScope::Run);
  po::options_description export_desc("Export");
  add_export_options(export_desc, e, StageScope::Run);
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
  // Every file of DIR has its fixed format (its name says which): -of would be dropped.
  if (!common.output_format.empty())
    fail(ExitCode::Usage, "", "-of '" + common.output_format +
         "': run writes each output in its own fixed format (see heatcover run --help); "
         "use the stage commands to write other formats");
  finish_classify_options(c, args.vm, common);
  finish_plan_options(p, args.vm);
  finish_export_options(e, args.vm, common);
  o.classify = c.options;
  o.plan = p.options;
  o.export_options = e.options;
  o.export_options.creation_options.clear();  // -co is heat.tif's, as in classify
  o.launch_file = p.launch_file;
  if (!p.record.empty()) o.records.push_back(p.record);
  // --max-pixels-per-cell given to run: cells.gpkg's statistics read as many samples.
  if (args.vm.count("max-pixels-per-cell") && !args.vm["max-pixels-per-cell"].defaulted())
    o.cells_max_pixels_per_cell = c.options.features.max_pixels_per_cell;
  o.overwrite = common.overwrite;
  pipeline::validate(o);

  const pipeline::RunResult r = pipeline::run_mission(o, make_progress(common));
  const auto& cls = r.classification;
  log_info(std::to_string(r.mission.graph.vertex_count()) + " cells with data in a " +
                      std::to_string(r.mission.heat.grid.rows) + " x " +
                      std::to_string(r.mission.heat.grid.cols) + " grid of " +
                      format_length(r.mission.heat.grid.cell_size_m) + " cells");
  std::string classes;
  for (size_t k = 0; k < cls.model_classes.size() && k < cls.predicted_per_class.size(); ++k)
    classes += (classes.empty() ? "" : ", ") + cls.model_classes[k] + " " +
               std::to_string(cls.predicted_per_class[k]);
  if (!classes.empty()) log_info("classes: " + classes);
  for (const auto& line : plan_summary_lines(r.mission)) log_info(line);
  log_info("mission " + std::to_string(r.mission_id) + " recorded; outputs in " + o.output_dir + ": " +
                      r.files_summary);
  return 0;
}

}  // namespace heatcover::cli
