#include "support/Exports.hpp"

#include <cmath>

#include "geo/Gdal.hpp"
#include "plan/HeatGraph.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

namespace heatcover::test {

geo::HeatRaster sample_heat(int rows, int cols) {
  geo::init_gdal();
  geo::HeatRaster h;
  h.grid = utm_grid(rows, cols, 780000, 2052000, 40, /*wkt2=*/true);
  const float levels[5] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) h.heat.push_back(levels[(r * 3 + c * 7 + r * c) % 5]);
  h.heat[static_cast<size_t>(rows - 1) * cols + cols - 1] = geo::kHeatNoData;
  return h;
}

out::RoutesDocument sample_routes(const geo::HeatRaster& heat, int uavs) {
  geo::init_gdal();
  OGRSpatialReference srs;
  srs.importFromWkt(heat.grid.crs_wkt.c_str());
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo::TransformPtr t = geo::make_transform(srs, geo::wgs84());
  out::RoutesDocument d;
  d.algorithm = "svrec";
  d.cell_size_m = heat.grid.cell_size_m;
  d.altitude_m = 40;
  d.speed_mps = 15;
  d.hover_s = 2;
  double covered = 0;
  for (int k = 1; k <= uavs; ++k) {
    out::UavRoute u;
    u.uav = k;
    u.algorithm = "svrec";
    u.endurance_m = 2000;
    const int row = 2 * (k - 1);
    std::vector<std::pair<int, int>> cells;
    for (int c = 1; c < 8; ++c) cells.push_back({row, c});
    cells.push_back({row + 1, 8});
    cells.push_back({row + 1, 7});  // back over a new cell
    double len = 0;
    for (size_t i = 0; i < cells.size(); ++i) {
      out::RoutePoint p;
      p.uav = k;
      p.seq = static_cast<int>(i);
      p.row = cells[i].first;
      p.col = cells[i].second;
      const geo::XY xy = heat.grid.center(p.row, p.col);
      double x = xy.x, y = xy.y;
      t->Transform(1, &x, &y);
      p.lon = x;
      p.lat = y;
      if (i > 0)
        len += heat.grid.cell_size_m * plan::step_length({cells[i - 1].first, cells[i - 1].second},
                                                         {p.row, p.col});
      p.cum_length_m = len;
      p.kind = i == 0 ? "launch" : (i == 3 ? "transit" : "cover");
      const float h = heat.heat[static_cast<size_t>(p.row) * heat.grid.cols + p.col];
      p.reward = p.kind == "transit" ? 0.0 : plan::reward_from_heat(h);
      if (p.kind != "transit") ++u.covered_cells;
      u.reward += p.reward;
      p.eta_s = len / d.speed_mps + d.hover_s * (u.covered_cells - 1);
      u.points.push_back(p);
    }
    u.length_m = len;
    u.duration_s = len / d.speed_mps + d.hover_s * u.covered_cells;
    covered += u.covered_cells;
    d.total_reward += u.reward;
    d.total_length_m += u.length_m;
    d.uavs.push_back(u);
  }
  d.cover_rate = covered / (heat.grid.rows * heat.grid.cols - 1);
  // One square no-fly zone (lon/lat) east of the routes.
  const auto& first = d.uavs.front().points.front();
  d.no_fly.push_back({{{first.lon + 0.004, first.lat - 0.001},
                       {first.lon + 0.005, first.lat - 0.001},
                       {first.lon + 0.005, first.lat},
                       {first.lon + 0.004, first.lat},
                       {first.lon + 0.004, first.lat - 0.001}}});
  return d;
}

std::string write_sample_inputs(const std::string& dir, int uavs) {
  const auto heat = sample_heat();
  geo::HeatWriteOptions ho;
  ho.overwrite = true;
  geo::write_heat_raster(heat, dir + "/heat.tif", ho);
  out::RoutesWriteOptions ro;
  ro.overwrite = true;
  out::write_routes_geojson(sample_routes(heat, uavs), dir + "/routes.geojson", ro);
  return dir;
}

int check_outputs(const std::string& path, std::string* log) {
  const RunResult r = run_shell(shell_quote(std::string(HEATCOVER_CHECK_OUTPUTS)) + " " + shell_quote(path) + " 2>&1");
  if (log) *log = r.out + r.err;
  return r.exit_code;
}

std::string gcs_sample(const std::string& name) { return std::string(HEATCOVER_TEST_DATA) + "/gcs-samples/" + name; }

}  // namespace heatcover::test
