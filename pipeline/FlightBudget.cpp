#include "pipeline/FlightBudget.hpp"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"

namespace heatcover::pipeline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMeanEarthRadiusM = 6371008.8;  // IUGG mean radius R1
constexpr double kRoundingMargin = 5e-4;

double great_circle_m(double lon1, double lat1, double lon2, double lat2) {
  const double d = kPi / 180;
  const double dlat = (lat2 - lat1) * d, dlon = (lon2 - lon1) * d;
  const double a = std::sin(dlat / 2) * std::sin(dlat / 2) +
                   std::cos(lat1 * d) * std::cos(lat2 * d) * std::sin(dlon / 2) * std::sin(dlon / 2);
  return 2 * kMeanEarthRadiusM * std::asin(std::min(1.0, std::sqrt(a)));
}

}  // namespace

Reserve parse_reserve(const std::string& text) {
  Reserve r;
  std::string t = text;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  if (t.empty()) fail(ExitCode::Usage, "", "--reserve is empty (give a share like 20%, a length like 1km or a time like 3min)");
  if (t.back() == '%') {
    t.pop_back();
    double pct = 0;
    try {
      pct = parse_number(t, "reserve");
    } catch (const Error&) {
      fail(ExitCode::Usage, "", "--reserve '" + text + "': not a percentage (like 20%)");
    }
    if (!(pct >= 0 && pct < 100))
      fail(ExitCode::Usage, "", "--reserve '" + text + "': the share must be from 0% to below 100%");
    if (pct > 0) r = {Reserve::Kind::Fraction, pct / 100};
    return r;
  }
  heatcover::Budget b;
  try {
    b = parse_budget(t, "reserve");
  } catch (const Error&) {
    fail(ExitCode::Usage, "", "--reserve '" + text + "': expected a share (20%), a length (1km) or a time (3min)");
  }
  if (!(b.value >= 0)) fail(ExitCode::Usage, "", "--reserve '" + text + "' must not be negative");
  if (b.value > 0) r = {b.kind == heatcover::Budget::Kind::Length ? Reserve::Kind::Length : Reserve::Kind::Duration, b.value};
  return r;
}

std::string format_reserve(const Reserve& r) {
  char buf[64];
  switch (r.kind) {
    case Reserve::Kind::None: return "none";
    case Reserve::Kind::Fraction: std::snprintf(buf, sizeof buf, "%g%%", r.value * 100); return buf;
    case Reserve::Kind::Length: return format_length(r.value);
    case Reserve::Kind::Duration: return format_duration(r.value);
  }
  return "none";
}

heatcover::Budget budget_after_reserve(const heatcover::Budget& e, const Reserve& r, double speed_mps,
                                       const std::string& who) {
  heatcover::Budget out = e;
  const bool length = e.kind == heatcover::Budget::Kind::Length;
  switch (r.kind) {
    case Reserve::Kind::None: return out;
    case Reserve::Kind::Fraction: out.value = e.value * (1 - r.value); break;
    case Reserve::Kind::Length: out.value = e.value - (length ? r.value : r.value / speed_mps); break;
    case Reserve::Kind::Duration: out.value = e.value - (length ? r.value * speed_mps : r.value); break;
  }
  if (!(out.value > 0))
    fail(ExitCode::Usage, "",
         who + ": --reserve " + format_reserve(r) + " leaves nothing of the endurance " +
             (length ? format_length(e.value) : format_duration(e.value)));
  return out;
}

double ground_length_factor(const geo::CellGrid& grid, const std::string& path) {
  geo::TransformPtr to_wgs = geo::make_transform(geo::grid_srs(grid, path), geo::wgs84());
  const double c = grid.cell_size_m;
  const double w = grid.cols * c, h = grid.rows * c;
  const double dirs[4][2] = {{1, 0}, {0, 1}, {M_SQRT1_2, M_SQRT1_2}, {M_SQRT1_2, -M_SQRT1_2}};
  double factor = 0;
  for (double fy : {0.0, 0.5, 1.0})
    for (double fx : {0.0, 0.5, 1.0})
      for (const auto& d : dirs) {
        const double x0 = grid.origin_x + fx * w, y0 = grid.origin_y - fy * h;
        double xs[2] = {x0, x0 + d[0] * c}, ys[2] = {y0, y0 + d[1] * c};
        if (!to_wgs->Transform(2, xs, ys)) continue;
        const double ground = std::max(geo::geodesic_distance_m(xs[0], ys[0], xs[1], ys[1]),
                                       great_circle_m(xs[0], ys[0], xs[1], ys[1]));
        factor = std::max(factor, ground / c);
      }
  if (!(factor > 0)) fail(ExitCode::Crs, path, "cannot transform the grid corners to WGS84");
  return factor * (1 + kRoundingMargin);
}

std::pair<double, double> camera_footprint_m(double hfov_deg, double vfov_deg, double altitude_m) {
  const double d = kPi / 180;
  return {2 * altitude_m * std::tan(hfov_deg * d / 2), 2 * altitude_m * std::tan(vfov_deg * d / 2)};
}

double altitude_to_see_cell_m(double hfov_deg, double vfov_deg, double cell_size_m) {
  const double narrow = std::min(hfov_deg, vfov_deg) * kPi / 180;
  return cell_size_m * std::sqrt(2.0) / (2 * std::tan(narrow / 2));
}

std::string camera_footprint_warning(double hfov_deg, double vfov_deg, double altitude_m, double cell_size_m) {
  const auto [w, h] = camera_footprint_m(hfov_deg, vfov_deg, altitude_m);
  const double need = cell_size_m * std::sqrt(2.0);
  if (std::min(w, h) >= need - 1e-9) return {};
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "the camera (%g x %g deg) sees %.1f x %.1f m of ground from %.1f m: a %.1f m cell at any heading "
                "needs %.1f m on the short side, so cells are only partly seen; fly at %.1f m or higher "
                "(--altitude) or use smaller cells",
                hfov_deg, vfov_deg, w, h, altitude_m, cell_size_m, need,
                std::ceil(altitude_to_see_cell_m(hfov_deg, vfov_deg, cell_size_m) * 10) / 10);
  return buf;
}

}  // namespace heatcover::pipeline
