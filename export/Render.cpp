#include "export/Render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "export/Palette.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::out {
namespace {

cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrey(90, 90, 90), kNoData(185, 185, 185);
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour,
          int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

// Text with a white halo so it stays readable on any heat colour.
void halo_text(cv::Mat& img, const std::string& s, cv::Point at, double scale, int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, kWhite, thickness + 3, cv::LINE_AA);
  cv::putText(img, s, at, kFont, scale, kBlack, thickness, cv::LINE_AA);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A round scale-bar length (1, 2 or 5 x 10^k metres) close to target_m.
double nice_length(double target_m) {
  const double p = std::pow(10.0, std::floor(std::log10(target_m)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target_m) return m * p;
  return p;
}

std::string length_label(double m) { return m >= 1000 ? fmt("%g km", m / 1000) : fmt("%g m", m); }
// A flown length (whole metres): km always with three decimals, so the legend lines align.
std::string flight_label(double m) { return m >= 1000 ? fmt("%.3f km", m / 1000) : fmt("%.0f m", m); }

// Direction of true north on the (north-up) grid, as a unit vector in image coordinates.
// Differs from straight up by the meridian convergence of the grid's projection.
cv::Point2d true_north(const geo::CellGrid& g) {
  try {
    OGRSpatialReference srs = geo::srs_from_user(g.crs_wkt);
    auto to_wgs = geo::make_transform(srs, geo::wgs84());
    auto to_grid = geo::make_transform(geo::wgs84(), srs);
    double x = g.origin_x + g.cols * g.cell_size_m / 2, y = g.origin_y - g.rows * g.cell_size_m / 2;
    double lon = x, lat = y;
    if (!to_wgs->Transform(1, &lon, &lat)) return {0, -1};
    double nx = lon, ny = lat + 0.01;
    if (!to_grid->Transform(1, &nx, &ny)) return {0, -1};
    const double dx = nx - x, dy = ny - y, n = std::hypot(dx, dy);
    if (!(n > 0)) return {0, -1};
    return {dx / n, -dy / n};
  } catch (const Error&) {
    return {0, -1};
  }
}

}  // namespace

cv::Mat render_quicklook_image(const geo::HeatRaster& heat, const RoutesDocument* routes,
                               const RenderOptions& options) {
  const DefaultStage stage("render");
  const auto& g = heat.grid;
  if (g.rows <= 0 || g.cols <= 0) fail(ExitCode::Data, "", "the heat raster is empty");
  const int s = std::max(1, std::min(40, options.map_size_px / std::max(g.rows, g.cols)));
  const int map_w = g.cols * s, map_h = g.rows * s;
  const int margin = 20, title_h = 70, panel_w = 360;  // room for "UAV 10: 10.00 km, 999 cells, R 9999"
  const int width = margin + map_w + margin + panel_w;
  const int height = std::max(title_h + map_h + margin, title_h + 560);
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const cv::Point origin(margin, title_h);

  // Heat cells; no-data in light grey.
  cv::Mat map = img(cv::Rect(origin.x, origin.y, map_w, map_h));
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const float h = heat.heat[static_cast<size_t>(r) * g.cols + c];
      const cv::Scalar colour = h >= 0 ? bgr(heat_colour(h)) : kNoData;
      cv::rectangle(map, cv::Rect(c * s, r * s, s, s), colour, cv::FILLED);
    }
  cv::rectangle(img, cv::Rect(origin.x - 1, origin.y - 1, map_w + 2, map_h + 2), kGrey, 1);

  auto centre = [&](const RoutePoint& p) {
    return cv::Point(origin.x + p.col * s + s / 2, origin.y + p.row * s + s / 2);
  };
  const int line_w = std::clamp(s / 3, 2, 5);
  // --sorties: sortie k of K in a lighter shade of its UAV's colour (sortie 1 the full
  // colour, the last one mixed half with white), as the legend says.
  const int sorties = routes ? std::max(1, routes->sorties) : 1;
  auto route_colour = [&](const UavRoute& u) {
    const Rgb c = uav_colour(u.uav);
    if (sorties <= 1) return bgr(c);
    const double t = 0.5 * double(u.sortie - 1) / double(sorties - 1);
    auto mix = [&](int v) { return static_cast<unsigned char>(std::lround(v + t * (255 - v))); };
    return bgr(Rgb{mix(c.r), mix(c.g), mix(c.b)});
  };
  int uav_count = 0;
  if (routes)
    for (const auto& u : routes->uavs) uav_count = std::max(uav_count, u.uav);
  if (routes) {
    for (const auto& u : routes->uavs)
      for (const auto& p : u.points)
        if (p.row < 0 || p.col < 0 || p.row >= g.rows || p.col >= g.cols)
          fail(ExitCode::Data, "",
               "UAV " + std::to_string(u.uav) + " waypoint " + std::to_string(p.seq) + " (row " +
                   std::to_string(p.row) + ", col " + std::to_string(p.col) +
                   ") is outside the heat raster: routes and raster do not belong together");
    // Routes: a black and white casing under the colour keeps them visible on every heat.
    for (const auto& u : routes->uavs) {
      std::vector<cv::Point> pts;
      for (const auto& p : u.points) pts.push_back(centre(p));
      cv::polylines(img, pts, false, kBlack, line_w + 4, cv::LINE_AA);
      cv::polylines(img, pts, false, kWhite, line_w + 2, cv::LINE_AA);
      cv::polylines(img, pts, false, route_colour(u), line_w, cv::LINE_AA);
      // Cover waypoints as small white dots (where the UAV hovers); transit points unmarked.
      if (s >= 8)
        for (const auto& p : u.points)
          if (p.kind == "cover") cv::circle(img, centre(p), 1, kWhite, cv::FILLED, cv::LINE_AA);
    }
    // Launch points on top: a white-bordered triangle with the UAV number.
    for (const auto& u : routes->uavs) {
      if (u.points.empty()) continue;
      const cv::Point c = centre(u.points.front());
      const int R = 11;
      std::vector<cv::Point> tri{{c.x, c.y - R}, {c.x - R, c.y + R * 3 / 4}, {c.x + R, c.y + R * 3 / 4}};
      cv::polylines(img, tri, true, kBlack, 5, cv::LINE_AA);
      cv::polylines(img, tri, true, kWhite, 3, cv::LINE_AA);
      cv::fillConvexPoly(img, tri, bgr(uav_colour(u.uav)), cv::LINE_AA);
      halo_text(img, std::to_string(u.uav), {c.x + R + 2, c.y - 4}, 0.55, 2);
    }
  }

  // North arrow (top right of the map).
  {
    const cv::Point2d n = true_north(g);
    const cv::Point base(origin.x + map_w - 35, origin.y + 75);
    const cv::Point tip(static_cast<int>(base.x + n.x * 45), static_cast<int>(base.y + n.y * 45));
    cv::circle(img, base + cv::Point(static_cast<int>(n.x * 22), static_cast<int>(n.y * 22)), 30,
               cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
    cv::arrowedLine(img, base, tip, kBlack, 3, cv::LINE_AA, 0, 0.4);
    halo_text(img, "N", {tip.x - 8, tip.y - 8}, 0.7, 2);
  }

  // Scale bar (bottom left of the map): alternating black and white halves.
  {
    const double map_width_m = g.cols * g.cell_size_m;
    const double bar_m = nice_length(map_width_m / 4);
    const int bar_px = static_cast<int>(std::lround(bar_m / g.cell_size_m * s));
    const cv::Point a(origin.x + 15, origin.y + map_h - 22);
    cv::rectangle(img, cv::Rect(a.x - 8, a.y - 28, bar_px + 70, 42), kWhite, cv::FILLED);
    cv::rectangle(img, cv::Rect(a.x, a.y, bar_px / 2, 8), kBlack, cv::FILLED);
    cv::rectangle(img, cv::Rect(a.x + bar_px / 2, a.y, bar_px - bar_px / 2, 8), kWhite, cv::FILLED);
    cv::rectangle(img, cv::Rect(a.x, a.y, bar_px, 8), kBlack, 1);
    text(img, "0", {a.x - 4, a.y - 6}, 0.45, kBlack);
    text(img, length_label(bar_m), {a.x + bar_px - 10, a.y - 6}, 0.45, kBlack);
  }

  // Title with the fleet totals.
  std::string title = options.title;
  if (title.empty()) {
    title = "heatcover quick look";
    if (routes)
      title += ": " + routes->algorithm + ", " + std::to_string(uav_count) + " UAVs" +
               (sorties > 1 ? " x " + std::to_string(sorties) + " sorties" : std::string()) + ", R = " +
               fmt("%.1f", routes->total_reward) + ", cover rate = " + fmt("%.1f%%", routes->cover_rate * 100);
  }
  text(img, title, {margin, 30}, 0.7, kBlack, 2);
  text(img,
       std::to_string(g.rows) + " x " + std::to_string(g.cols) + " cells of " + fmt("%g m", g.cell_size_m) +
           (routes ? ", total flight " + flight_label(std::round(routes->total_length_m)) : std::string()),
       {margin, 55}, 0.5, kGrey);

  // Legend panel: heat colour bar, then one line per UAV.
  const int px = origin.x + map_w + margin + 10;
  int py = title_h + 10;
  text(img, "Heat (people in danger)", {px, py}, 0.55, kBlack, 1);
  py += 16;
  const int bar_h = 200, bar_w = 26;
  for (int i = 0; i < bar_h; ++i) {
    const double h = 1.0 - static_cast<double>(i) / (bar_h - 1);
    cv::line(img, {px, py + i}, {px + bar_w, py + i}, bgr(heat_colour(h)));
  }
  cv::rectangle(img, cv::Rect(px, py, bar_w, bar_h), kBlack, 1);
  const char* labels[] = {"1.0  highest", "0.75", "0.5", "0.25", "0.0  none"};
  for (int k = 0; k < 5; ++k) {
    const int y = py + k * (bar_h - 1) / 4;
    cv::line(img, {px + bar_w, y}, {px + bar_w + 5, y}, kBlack);
    text(img, labels[k], {px + bar_w + 9, y + 5}, 0.45, kBlack);
  }
  py += bar_h + 20;
  cv::rectangle(img, cv::Rect(px, py - 10, 14, 14), kNoData, cv::FILLED);
  cv::rectangle(img, cv::Rect(px, py - 10, 14, 14), kGrey, 1);
  text(img, "no data", {px + 22, py + 2}, 0.45, kBlack);
  py += 30;
  if (routes) {
    text(img, sorties > 1 ? "Routes (lighter = later sortie)" : "Routes (triangle = launch)", {px, py},
         0.55, kBlack, 1);
    py += 22;
    for (const auto& u : routes->uavs) {
      if (py > height - 15) break;
      cv::line(img, {px, py - 5}, {px + 30, py - 5}, kBlack, line_w + 4, cv::LINE_AA);
      cv::line(img, {px, py - 5}, {px + 30, py - 5}, kWhite, line_w + 2, cv::LINE_AA);
      cv::line(img, {px, py - 5}, {px + 30, py - 5}, route_colour(u), line_w, cv::LINE_AA);
      text(img,
           "UAV " + std::to_string(u.uav) + (sorties > 1 ? " s" + std::to_string(u.sortie) : std::string()) + ": " + flight_label(std::round(u.length_m)) + ", " +
               std::to_string(u.covered_cells) + " cells, R " + fmt("%.0f", u.reward),
           {px + 38, py}, 0.45, kBlack);
      py += 22;
    }
  }
  return img;
}

void write_png(const cv::Mat& image, const std::string& path, const std::string& target) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    fail(ExitCode::Output, target, std::string("cannot write PNG: ") + e.what());
  }
  if (!ok) fail(ExitCode::Output, target, "cannot write PNG");
}

void render_quicklook(const std::string& heat_path, const RoutesDocument* routes, const std::string& png_path,
                      const RenderOptions& options) {
  const DefaultStage stage("render");
  geo::HeatReadOptions ro;
  const geo::HeatRaster heat = geo::read_heat_raster(heat_path, ro);
  const cv::Mat image = render_quicklook_image(heat, routes, options);
  AtomicOutput out(png_path, options.overwrite);
  // The stdout buffer's temporary name has no .png extension: encode in memory.
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) fail(ExitCode::Output, png_path, "cannot encode PNG");
  write_file_checked(out.temp_path(), std::string_view(reinterpret_cast<const char*>(png.data()), png.size()),
                     png_path);
  out.commit();
}

}  // namespace heatcover::out
