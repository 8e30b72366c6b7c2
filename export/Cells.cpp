#include "export/Cells.hpp"

#include <map>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "plan/HeatGraph.hpp"

namespace heatcover::out {

std::vector<CellInfo> cells_from_heat(const geo::HeatRaster& heat, const RoutesDocument& routes,
                                      bool only_covered) {
  std::map<std::pair<int, int>, int> covered;
  for (const auto& u : routes.uavs)
    for (const auto& p : u.points)
      if (p.kind == "launch" || p.kind == "cover") covered.emplace(std::make_pair(p.row, p.col), u.uav);

  OGRSpatialReference grid_srs = geo::srs_from_user(heat.grid.crs_wkt);
  geo::TransformPtr to_wgs84 = geo::make_transform(grid_srs, geo::wgs84());
  std::vector<CellInfo> out;
  const auto& g = heat.grid;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * g.cols + c;
      const float h = heat.heat[i];
      if (!(h >= 0)) continue;
      auto it = covered.find({r, c});
      if (only_covered && it == covered.end()) continue;
      CellInfo cell;
      cell.row = r;
      cell.col = c;
      cell.heat = h;
      cell.reward = plan::reward_from_heat(h);
      cell.covered_by = it == covered.end() ? 0 : it->second;
      if (!heat.class_index.empty() && heat.class_index[i] != geo::kClassNoData &&
          heat.class_index[i] < heat.class_names.size())
        cell.class_name = heat.class_names[heat.class_index[i]];
      const geo::XY tl = g.top_left(r, c);
      const double s = g.cell_size_m;
      // Counter-clockwise (RFC 7946 exterior ring order): TL, BL, BR, TR, TL.
      double xs[5] = {tl.x, tl.x, tl.x + s, tl.x + s, tl.x};
      double ys[5] = {tl.y, tl.y - s, tl.y - s, tl.y, tl.y};
      if (!to_wgs84->Transform(5, xs, ys))
        fail(ExitCode::Crs, "", "cannot transform cell " + std::to_string(r) + "," +
                                           std::to_string(c) + " to WGS84");
      for (int k = 0; k < 5; ++k) cell.ring[k] = {xs[k], ys[k]};
      out.push_back(cell);
    }
  return out;
}

}  // namespace heatcover::out
