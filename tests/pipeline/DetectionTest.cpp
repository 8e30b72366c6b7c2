// Detection in the plan stage (docs/detection.md): E reported equals E recomputed from the
// routes' waypoints and the heat; --pod 1 gives the same routes as no option; the members
// survive a write and read of routes.geojson; --covered counts earlier passes by POD; the
// per-class widths name the raster's classes; bad values are one-line errors, nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"
#include "pipeline/PlanMission.hpp"
#include "support/Grids.hpp"
#include "support/Rasters.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {

constexpr int kN = 16;

// Cold (heat 0.25, r 0.5) but for a 3 x 3 hot patch (heat 1, r 10) beside the launch.
geo::HeatRaster hot_patch() {
  std::vector<float> heat(size_t(kN) * kN, 0.25f);
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) heat[size_t(r * kN + c)] = 1.0f;
  return test::heat_on_grid(test::utm_grid(kN, kN), heat);
}

pipeline::PlanOptions options(double pod, int sorties) {
  pipeline::PlanOptions o;
  o.heat_path = "heat.tif";
  o.endurance = {heatcover::Budget{heatcover::Budget::Kind::Length, 1200}};
  o.start_cells = {{0, 0}};
  o.sorties = sorties;
  o.planner.time_limit_s = 0;
  o.planner.max_iterations = 200;
  if (pod > 0) o.detection.kind = plan::DetectionModel::Kind::Pod, o.detection.pod = pod;
  return o;
}

// E recomputed from the document alone: passes in eta order, r from the heat (paper eq. 3).
double recompute_e(const out::RoutesDocument& doc, const std::vector<float>& heat, double pod) {
  struct Pass { double eta; int row, col; };
  std::vector<Pass> passes;
  for (const auto& u : doc.uavs)
    for (const auto& p : u.points)
      if (p.kind != "transit") passes.push_back({p.eta_s, p.row, p.col});
  std::stable_sort(passes.begin(), passes.end(), [](const Pass& a, const Pass& b) { return a.eta < b.eta; });
  std::map<int, int> k;
  double e = 0;
  for (const auto& p : passes) {
    const double h = heat[size_t(p.row * kN + p.col)];
    const double r = h >= 1 ? 10 : 10 * h - 2;
    e += r * std::pow(1 - pod, k[p.row * kN + p.col]++) * pod;
  }
  return e;
}

}  // namespace

TEST(PlanDetection, ReportedEIsRecomputedFromTheWaypoints) {
  geo::init_gdal();
  const geo::HeatRaster heat = hot_patch();
  const auto m = pipeline::plan_mission(heat, options(0.5, 3), no_progress());
  const double e = recompute_e(m.routes, heat.heat, 0.5);
  EXPECT_NEAR(m.routes.expected_reward, e, 1e-9 * e);
  double sum = 0;
  for (const auto& u : m.routes.uavs) sum += u.expected_reward;
  EXPECT_NEAR(sum, e, 1e-9 * e);
  // pod_cum after the k-th pass over a cell is 1 - 0.5^k, in eta order.
  std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> by_cell;
  for (const auto& u : m.routes.uavs)
    for (const auto& p : u.points)
      if (p.kind != "transit") {
        EXPECT_DOUBLE_EQ(p.pod, 0.5);
        by_cell[{p.row, p.col}].emplace_back(p.eta_s, p.pod_cum);
      } else {
        EXPECT_LT(p.pod, 0);
      }
  for (auto& [cell, v] : by_cell) {
    std::sort(v.begin(), v.end());
    for (size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(v[k].second, 1 - std::pow(0.5, double(k + 1)), 1e-12);
  }
  // A repeated cell's reward goes with its first pass in eta order; R stays the distinct cells'.
  std::map<std::pair<int, int>, std::pair<double, double>> first;  // cell -> (eta, reward)
  double r_total = 0;
  for (const auto& u : m.routes.uavs)
    for (const auto& p : u.points) {
      r_total += p.reward;
      if (p.kind == "transit") continue;
      auto it = first.find({p.row, p.col});
      if (it == first.end() || p.eta_s < it->second.first) first[{p.row, p.col}] = {p.eta_s, p.reward};
    }
  double distinct = 0;
  for (const auto& [cell, f] : first) {
    const double h = heat.heat[size_t(cell.first * kN + cell.second)];
    EXPECT_NEAR(f.second, h >= 1 ? 10 : 10 * h - 2, 1e-9);
    distinct += f.second;
  }
  EXPECT_NEAR(r_total, distinct, 1e-6);
  EXPECT_NEAR(m.routes.total_reward, distinct, 1e-6);
  // Repeating the hot patch pays: today's plan finds less under the same model.
  const auto today = pipeline::plan_mission(heat, options(0, 3), no_progress());
  EXPECT_GE(e, 1.15 * recompute_e(today.routes, heat.heat, 0.5));
}

TEST(PlanDetection, PodOneGivesTheSameRoutes) {
  geo::init_gdal();
  const auto a = pipeline::plan_mission(hot_patch(), options(0, 2), no_progress());
  const auto b = pipeline::plan_mission(hot_patch(), options(1.0, 2), no_progress());
  ASSERT_EQ(a.routes.uavs.size(), b.routes.uavs.size());
  EXPECT_TRUE(a.routes.detection.model.empty());
  EXPECT_EQ(b.routes.detection.model, "pod");
  EXPECT_NEAR(b.routes.expected_reward, a.routes.total_reward, 1e-9);
  for (size_t v = 0; v < a.routes.uavs.size(); ++v) {
    ASSERT_EQ(a.routes.uavs[v].points.size(), b.routes.uavs[v].points.size());
    for (size_t i = 0; i < a.routes.uavs[v].points.size(); ++i) {
      const auto &p = a.routes.uavs[v].points[i], &q = b.routes.uavs[v].points[i];
      EXPECT_EQ(p.row, q.row);
      EXPECT_EQ(p.col, q.col);
      EXPECT_EQ(p.kind, q.kind);
      EXPECT_EQ(p.eta_s, q.eta_s);
    }
  }
}

TEST(PlanDetection, MembersSurviveWriteAndRead) {
  geo::init_gdal();
  auto o = options(0.5, 1);
  o.detection.one_subject = true;
  const auto m = pipeline::plan_mission(hot_patch(), o, no_progress());
  const std::string path = test::temp_dir("plan-detection") + "/routes.geojson";
  out::write_routes_geojson(m.routes, path, {});
  const out::RoutesDocument d = out::read_routes_geojson(path);
  EXPECT_EQ(d.detection.model, "pod");
  EXPECT_EQ(d.detection.pod, 0.5);
  EXPECT_EQ(d.detection.subject, "one");
  EXPECT_NEAR(d.expected_reward, m.routes.expected_reward, 1e-9 * m.routes.expected_reward);
  EXPECT_GT(d.pos, 0);
  EXPECT_NEAR(d.pos, m.routes.pos, 1e-12);
  ASSERT_FALSE(d.uavs.empty());
  EXPECT_NEAR(d.uavs[0].pos, m.routes.uavs[0].pos, 1e-12);
  EXPECT_EQ(d.uavs[0].points[1].pod_cum, m.routes.uavs[0].points[1].pod_cum);
  // POS = sum POA x PODcum over the passed cells (one pass each here).
  double sum_heat = 0;
  for (float h : hot_patch().heat) sum_heat += h;
  double pos = 0;
  for (const auto& p : d.uavs[0].points)
    if (p.kind != "transit") pos += hot_patch().heat[size_t(p.row * kN + p.col)] / sum_heat * 0.5;
  EXPECT_NEAR(d.pos, pos, 1e-9);
}

TEST(PlanDetection, CoveredPassesCountByPod) {
  geo::init_gdal();
  const std::string dir = test::temp_dir("plan-detection-covered");
  const geo::HeatRaster heat = hot_patch();
  const auto first = pipeline::plan_mission(heat, options(0.5, 1), no_progress());
  out::write_routes_geojson(first.routes, dir + "/first.geojson", {});
  auto o = options(0.5, 1);
  o.heat_path = dir + "/heat.tif";
  o.covered_sources = {dir + "/first.geojson"};
  const auto second = pipeline::plan_mission(heat, o, no_progress());
  // A cell the first mission passed once starts at PODcum 0.5: its next pass gives 0.75.
  std::map<std::pair<int, int>, int> before;
  for (const auto& u : first.routes.uavs)
    for (const auto& p : u.points)
      if (p.kind != "transit") ++before[{p.row, p.col}];
  int repeated = 0;
  for (const auto& u : second.routes.uavs)
    for (const auto& p : u.points)
      if (p.kind != "transit" && before.count({p.row, p.col})) {
        EXPECT_NEAR(p.pod_cum, 0.75, 1e-12);
        ++repeated;
      }
  EXPECT_GT(repeated, 0);  // the hot patch is worth 10 x 0.25 on a second pass, cold cells 0.5 x 0.5
}

TEST(PlanDetection, WidthsPerClassNameTheRastersClasses) {
  geo::init_gdal();
  geo::HeatRaster heat = hot_patch();
  heat.class_names = {"building", "tree"};
  heat.class_index.assign(heat.heat.size(), 1);
  auto o = options(0, 1);
  o.detection.kind = plan::DetectionModel::Kind::SweepWidth;
  o.detection.by_class = true;
  o.detection.width_by_class = {{"rubble", 5}};
  const std::string msg = test::usage_error([&] { pipeline::plan_mission(heat, o, no_progress()); });
  EXPECT_NE(msg.find("no class 'rubble'"), std::string::npos) << msg;
  o.detection.width_by_class = {{"tree", 6}};
  const auto m = pipeline::plan_mission(heat, o, no_progress());
  EXPECT_EQ(m.routes.detection.model, "sweep_width");
  ASSERT_EQ(m.routes.detection.sweep_width_by_class.size(), 1u);
  EXPECT_NEAR(m.routes.detection.sweep_width_by_class[0].second, 6, 1e-3);
  for (const auto& p : m.routes.uavs[0].points) {
    if (p.kind == "transit") continue;
    EXPECT_NEAR(p.pod, 1 - std::exp(-6.0 / 40), 1e-12);
  }
}

TEST(PlanDetection, BadValuesAreOneLineErrorsAndWriteNothing) {
  const std::string dir = test::temp_dir("plan-detection-cli");
  geo::init_gdal();
  geo::write_heat_raster(hot_patch(), dir + "/heat.tif", {});
  test::write_text(dir + "/widths.csv", "class,width\ntree,-3m\n");
  const std::vector<std::vector<std::string>> bad = {
      {"--pod", "0"}, {"--pod", "1.5"}, {"--sweep-width", "-5m"}, {"--sweep-width", "tree=6m"},
      {"--sweep-width", dir + "/widths.csv"}, {"--subject", "two"}, {"--pod", "0.5", "--sweep-width", "30m"}};
  for (const auto& extra : bad) {
    std::vector<std::string> args = {"plan", dir + "/heat.tif", "--start-cell", "0,0", "--endurance", "1km",
                                     "--iterations", "20", "-o", dir + "/routes.geojson"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_heatcover(args);
    EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(test::file_exists(dir + "/routes.geojson")) << extra[1];
  }
}

TEST(PlanDetection, RecordProgressAndPosterior) {
  const std::string dir = test::temp_dir("plan-detection-record");
  geo::init_gdal();
  const geo::HeatRaster heat = hot_patch();
  geo::write_heat_raster(heat, dir + "/heat.tif", {});
  const std::string rec = dir + "/record.gpkg";
  for (int k = 1; k <= 2; ++k) {
    std::vector<std::string> args = {"plan", dir + "/heat.tif", "--start-cell", "0,0", "--endurance", "1km", "--iterations",
                                     "50", "--pod", "0.5", "--record", rec, "-o",
                                     dir + "/m" + std::to_string(k) + ".geojson", "-q"};
    if (k == 2) args.insert(args.end(), {"--covered", rec});
    const auto r = test::run_heatcover(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto progress = test::run_heatcover({"missions", rec, "--progress"});
  ASSERT_EQ(progress.exit_code, 0) << progress.err;
  const auto m1 = out::read_routes_geojson(dir + "/m1.geojson"), m2 = out::read_routes_geojson(dir + "/m2.geojson");
  char day[64];
  std::snprintf(day, sizeof day, "%12.3f", m1.expected_reward + m2.expected_reward);
  EXPECT_NE(progress.out.find("POS_day"), std::string::npos) << progress.out;
  EXPECT_NE(progress.out.find(day), std::string::npos) << progress.out;
  const auto post = test::run_heatcover({"missions", rec, "--posterior", "-o", dir + "/posterior.tif"});
  ASSERT_EQ(post.exit_code, 0) << post.err;
  // h (1 - PODcum), PODcum = 1 - 0.5^passes from the two routes files' waypoints.
  std::map<int, int> passes;
  for (const auto* doc : {&m1, &m2})
    for (const auto& u : doc->uavs)
      for (const auto& p : u.points)
        if (p.kind != "transit") ++passes[p.row * kN + p.col];
  const geo::HeatRaster after = geo::read_heat_raster(dir + "/posterior.tif");
  ASSERT_EQ(after.heat.size(), heat.heat.size());
  EXPECT_EQ(after.grid.origin_x, heat.grid.origin_x);
  for (size_t i = 0; i < heat.heat.size(); ++i) {
    const int k = passes.count(int(i)) ? passes[int(i)] : 0;
    EXPECT_NEAR(after.heat[i], heat.heat[i] * std::pow(0.5, k), 1e-6) << i;
  }
  EXPECT_TRUE(test::file_exists(dir + "/posterior.qml"));
  // The record's per-cell view, read with the sqlite3 client: passes and PODcum of a cell both
  // missions passed (mission 2 planned with --covered on mission 1).
  int both = -1;
  for (const auto& [cell, k] : passes)
    if (k == 2) both = cell;
  ASSERT_GE(both, 0) << "no cell passed by both missions";
  {
    const auto q = test::run_shell("sqlite3 " + rec + " 'SELECT passes, pod_cum FROM detection_coverage WHERE row = " +
                                   std::to_string(both / kN) + " AND col = " + std::to_string(both % kN) + "'");
    EXPECT_EQ(q.out, "2|0.75\n") << q.err;
  }
  // A record without missions is refused in one line, nothing written.
  ASSERT_EQ(test::run_shell("cp " + rec + " " + dir + "/empty.gpkg && sqlite3 " + dir + "/empty.gpkg 'DELETE FROM mission'")
                .exit_code, 0);
  const auto empty = test::run_heatcover({"missions", dir + "/empty.gpkg", "--posterior", "-o", dir + "/none.tif"});
  EXPECT_EQ(empty.exit_code, 4) << empty.err;
  EXPECT_EQ(std::count(empty.err.begin(), empty.err.end(), '\n'), 1) << empty.err;
  EXPECT_FALSE(test::file_exists(dir + "/none.tif"));
}
