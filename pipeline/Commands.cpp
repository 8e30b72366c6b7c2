#include "pipeline/Commands.hpp"

namespace heatcover::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"info", "describe what heatcover will do with a raster (JSON)", info_command},
      {"tile", "cut an image into 40 m cells in real coordinates", tile_command},
      {"classify", "classify cells into heat (SVM from labels, a model, or land cover)", classify_command},
      {"plan", "plan UAV routes over a heat raster", plan_command},
      {"export", "write routes for QGIS and ground stations (KML, GPX, .plan, .waypoints, GPKG)", export_command},
      {"render", "draw a quick-look PNG of a heat raster and routes", render_command},
      {"run", "tile, classify, plan and export in one go", run_command},
      {"missions", "list or show missions in a mission record", missions_command},
      {"bench", "benchmarks: paper tables, TOP instances, speed", bench_command},
  };
  return list;
}

}  // namespace heatcover::cli
