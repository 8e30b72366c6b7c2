#pragma once
// The options that place a run on a global cell grid and cut one shard out of it
// (geo/GridPlacement.hpp, docs/large-imagery.md, "Sharded runs"), declared once for info, tile, classify
// and run: --grid-origin X,Y --grid-crs EPSG:N, --grid-from REF.tif, --srcwin XOFF YOFF
// XSIZE YSIZE (cells), --projwin ULX ULY LRX LRY (grid CRS).
#include <array>
#include <string>
#include <vector>

#include "geo/Raster.hpp"
#include "pipeline/Cli.hpp"

namespace heatcover::cli {

struct GridCli {
  std::string origin, crs, from;
  std::vector<std::string> srcwin, projwin;  // 4 tokens, or one "a,b,c,d"
};

void add_grid_options(po::options_description& desc, GridCli& g);

// Parses and checks the combinations (exit 2): --grid-origin needs --grid-crs; --grid-from
// excludes --grid-origin, --grid-crs, -t_srs and --cell-size; --grid-crs excludes -t_srs;
// --srcwin excludes --projwin. Fills grid.placement (and needs vm for what was given).
void finish_grid_options(const GridCli& g, const po::variables_map& vm, geo::GridOptions& grid);

// The parsers (fuzzed in tests/fuzz/FuzzGridOptions.cpp); throw Error(Usage).
geo::XY parse_grid_origin(const std::string& text);
std::array<long long, 4> parse_srcwin(const std::vector<std::string>& tokens);
std::array<double, 4> parse_projwin(const std::vector<std::string>& tokens);

}  // namespace heatcover::cli
