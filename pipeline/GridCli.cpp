#include "pipeline/GridCli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/Error.hpp"
#include "core/Units.hpp"

namespace heatcover::cli {
namespace {

// "a b c d" as four tokens or "a,b,c,d" as one (GDAL takes four; the comma form lets a
// negative coordinate through: --projwin=-100,200,300,0).
std::vector<std::string> four_values(const std::vector<std::string>& tokens, const std::string& option) {
  std::vector<std::string> v;
  for (const auto& t : tokens) {
    size_t start = 0;
    while (true) {
      const size_t comma = t.find(',', start);
      v.push_back(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (v.size() != 4)
    fail(ExitCode::Usage, "", "--" + option + " takes 4 values (" +
                                         (option == "srcwin" ? std::string("XOFF YOFF XSIZE YSIZE") : std::string("ULX ULY LRX LRY")) +
                                         "), got " + std::to_string(v.size()));
  return v;
}

double number(const std::string& text, const std::string& option) {
  try {
    return parse_number(text, option);
  } catch (const Error& e) {
    fail(ExitCode::Usage, "", e.message());
  }
}

// --srcwin and --projwin take at most four tokens, so that IMAGE may follow them
// (`info --srcwin 0 0 16 16 scene.tif`), as in gdal_translate.
class FourTokens : public po::typed_value<std::vector<std::string>> {
 public:
  explicit FourTokens(std::vector<std::string>* v) : po::typed_value<std::vector<std::string>>(v) { multitoken(); }
  unsigned max_tokens() const override { return 4; }
};

}  // namespace

geo::XY parse_grid_origin(const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    fail(ExitCode::Usage, "", "--grid-origin '" + text + "': expected X,Y in the grid CRS");
  return {number(text.substr(0, comma), "grid-origin"), number(text.substr(comma + 1), "grid-origin")};
}

std::array<long long, 4> parse_srcwin(const std::vector<std::string>& tokens) {
  const std::vector<std::string> v = four_values(tokens, "srcwin");
  std::array<long long, 4> out{};
  for (int i = 0; i < 4; ++i) {
    const double d = number(v[size_t(i)], "srcwin");
    if (d != std::floor(d) || std::fabs(d) > 1e9)
      fail(ExitCode::Usage, "", "--srcwin '" + v[size_t(i)] + "': expected a whole number of cells");
    out[size_t(i)] = static_cast<long long>(d);
  }
  if (out[2] <= 0 || out[3] <= 0)
    fail(ExitCode::Usage, "", "--srcwin XOFF YOFF XSIZE YSIZE: the sizes must be positive, got " +
                                         std::to_string(out[2]) + " x " + std::to_string(out[3]));
  return out;
}

std::array<double, 4> parse_projwin(const std::vector<std::string>& tokens) {
  const std::vector<std::string> v = four_values(tokens, "projwin");
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i) out[size_t(i)] = number(v[size_t(i)], "projwin");
  return out;
}

void add_grid_options(po::options_description& desc, GridCli& g) {
  desc.add_options()
      ("grid-origin", po::value(&g.origin), "X,Y: a corner of the global cell lattice in the --grid-crs (shards of different files share the grid)")
      ("grid-crs", po::value(&g.crs), "grid CRS of the global lattice (EPSG:N, projected in metres); alone, the lattice corner is 0,0")
      ("grid-from", po::value(&g.from), "take the grid CRS, cell size and lattice from REF.tif (a heat raster of another shard or run)")
      ("srcwin", new FourTokens(&g.srcwin), "XOFF YOFF XSIZE YSIZE: process only these cells of the grid (columns XOFF.., rows YOFF..)")
      ("projwin", new FourTokens(&g.projwin), "ULX ULY LRX LRY: process only the cells whose centre is inside this box of the grid CRS");
}

void finish_grid_options(const GridCli& g, const po::variables_map& vm, geo::GridOptions& grid) {
  geo::GridPlacement& p = grid.placement;
  const bool t_srs = vm.count("t_srs") && !vm["t_srs"].as<std::string>().empty();
  const bool cell_size = vm.count("cell-size") && !vm["cell-size"].defaulted();
  if (!g.origin.empty() && g.crs.empty())
    fail(ExitCode::Usage, "", "--grid-origin needs --grid-crs (the automatic grid CRS may differ between shards)");
  if (!g.from.empty() && (!g.origin.empty() || !g.crs.empty() || t_srs || cell_size))
    fail(ExitCode::Usage, "", "--grid-from sets the grid CRS, cell size and origin: do not combine it with --grid-origin, --grid-crs, -t_srs or --cell-size");
  if (!g.crs.empty() && t_srs)
    fail(ExitCode::Usage, "", "give --grid-crs or -t_srs, not both");
  if (!g.srcwin.empty() && !g.projwin.empty())
    fail(ExitCode::Usage, "", "give --srcwin or --projwin, not both");
  if (!g.origin.empty()) p.origin = parse_grid_origin(g.origin);
  p.grid_crs = g.crs;
  p.grid_from = g.from;
  if (!g.srcwin.empty()) p.srcwin = parse_srcwin(g.srcwin);
  if (!g.projwin.empty()) p.projwin = parse_projwin(g.projwin);
}

}  // namespace heatcover::cli
