// The quick look drawn in memory: heat colours where the cells are, UAV colours along the
// routes, and a legend panel beside the map.
#include "export/Render.hpp"

#include <gtest/gtest.h>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "export/Palette.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

bool is(const cv::Vec3b& p, Rgb c) { return p[0] == c.b && p[1] == c.g && p[2] == c.r; }

TEST(Render, CellsRoutesAndLegend) {
  const auto heat = test::sample_heat(10, 20);
  const auto routes = test::sample_routes(heat, 2);
  RenderOptions o;
  o.map_size_px = 400;  // 20 px per cell
  const cv::Mat img = render_quicklook_image(heat, &routes, o);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, 20 + 20 * 20 + 20 + 360);  // margins, map, legend panel
  // Map origin is (20, 70); a cell no route touches shows its heat colour at its centre.
  const int r = 9, c = 15;
  const float h = heat.heat[r * 20 + c];
  EXPECT_TRUE(is(img.at<cv::Vec3b>(70 + r * 20 + 10, 20 + c * 20 + 10), heat_colour(h)));
  // Midway between two consecutive waypoints of UAV 2 the line has UAV 2's colour.
  const auto& a = routes.uavs[1].points[4];
  const auto& b = routes.uavs[1].points[5];
  const cv::Point mid(20 + (a.col + b.col) * 10 + 10, 70 + (a.row + b.row) * 10 + 10);
  EXPECT_TRUE(is(img.at<cv::Vec3b>(mid), uav_colour(2)));
  // Without routes, no UAV colour anywhere.
  const cv::Mat plain = render_quicklook_image(heat, nullptr, o);
  int n = 0;
  for (int y = 0; y < plain.rows; ++y)
    for (int x = 0; x < plain.cols; ++x) n += is(plain.at<cv::Vec3b>(y, x), uav_colour(2));
  EXPECT_EQ(n, 0);
}

TEST(Render, RoutesOutsideTheRasterAreRefused) {
  const auto heat = test::sample_heat(10, 20);
  auto routes = test::sample_routes(heat, 1);
  routes.uavs[0].points[2].row = 10;
  EXPECT_THROW(render_quicklook_image(heat, &routes, {}), Error);
}

}  // namespace
