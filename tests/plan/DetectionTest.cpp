// plan/Detection.hpp in closed form: POD from a sweep width, the cumulative POD of passes,
// E and POS of a plan, the per-class PODs and the posterior (Bayes, sums to 1 for one subject).
#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "plan/Detection.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

Route route(std::vector<std::pair<Cell, WaypointKind>> wps) {
  Route r;
  for (const auto& [c, k] : wps) r.waypoints.push_back({c, k, 0});
  return r;
}

}  // namespace

TEST(Detection, SweepWidthGivesTheExponentialDetectionFunction) {
  EXPECT_NEAR(pod_from_sweep_width(40, 40), 1 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(pod_from_sweep_width(20, 40), 1 - std::exp(-0.5), 1e-12);
  EXPECT_NEAR(cumulative_pod({0.3, 0.3}), 1 - 0.7 * 0.7, 1e-12);
}

TEST(Detection, OneCellTwoPassesByTwoRoutes) {
  const double p = 0.4;
  const HeatGraph g = HeatGraph::from_rewards(1, 2, {3.0, 5.0});
  Plan plan;
  plan.routes.push_back(route({{{0, 0}, WaypointKind::Launch}, {{0, 1}, WaypointKind::Cover}}));
  plan.routes.push_back(route({{{0, 0}, WaypointKind::Transit}, {{0, 1}, WaypointKind::Cover},
                               {{0, 1}, WaypointKind::Cover}}));  // twice in one route: one pass
  const std::vector<double> pod(2, p);
  const std::vector<double> poa = {0.25, 0.75};
  const DetectionReport d = evaluate_detection(g, g.rewards(), pod, {}, poa, plan, {{0, 10}, {0, 20, 30}});
  const double cum = 1 - (1 - p) * (1 - p);
  EXPECT_NEAR(d.cell_pod_cum[1], cum, 1e-12);
  EXPECT_EQ(d.cell_passes[1], 2);
  EXPECT_NEAR(d.expected_reward, 3 * p + 5 * cum, 1e-12);
  EXPECT_NEAR(d.route_expected_reward[1], 5 * (1 - p) * p, 1e-12);
  EXPECT_NEAR(d.pos, 0.25 * p + 0.75 * cum, 1e-12);
  EXPECT_NEAR(d.pod_cum[1][1], cum, 1e-12);
  EXPECT_EQ(d.pod_cum[1][2], -1);
  EXPECT_NEAR(d.pod[0][1], p, 1e-12);
}

TEST(Detection, EarlierPassesReduceWhatAPassAdds) {
  const HeatGraph g = HeatGraph::from_rewards(1, 1, {10.0});
  Plan plan;
  plan.routes.push_back(route({{{0, 0}, WaypointKind::Launch}}));
  const DetectionReport d = evaluate_detection(g, g.rewards(), {0.5}, {0.5}, {1.0}, plan, {});
  EXPECT_NEAR(d.expected_reward, 10 * 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(d.pos_before, 0.5, 1e-12);
  EXPECT_NEAR(d.cell_pod_cum[0], 0.75, 1e-12);
}

TEST(Detection, PodOneGivesTheReward) {
  const HeatGraph g = HeatGraph::from_rewards(1, 3, {1.0, 2.0, 4.0});
  Plan plan;
  plan.routes.push_back(route({{{0, 0}, WaypointKind::Launch}, {{0, 1}, WaypointKind::Cover}, {{0, 2}, WaypointKind::Cover}}));
  EXPECT_DOUBLE_EQ(evaluate_detection(g, g.rewards(), {1, 1, 1}, {}, {}, plan, {}).expected_reward, 7.0);
}

TEST(Detection, PosteriorIsBayesAndSumsToOneForOneSubject) {
  const std::vector<float> heat = {0.2f, 0.6f, 0.2f, -1.0f};
  const std::vector<double> cum = {0.0, 0.8, 0.5, 0.0};
  const std::vector<double> poa = subject_poa(heat);
  EXPECT_NEAR(poa[1], 0.6, 1e-6);
  EXPECT_EQ(poa[3], 0);
  const std::vector<double> post = posterior_poa(poa, cum);
  double sum = 0;
  for (double x : post) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const double pos = 0.6 * 0.8 + 0.2 * 0.5;
  for (size_t i = 0; i < poa.size(); ++i) EXPECT_NEAR(post[i], poa[i] * (1 - cum[i]) / (1 - pos), 1e-6);
  const std::vector<float> many = posterior_heat(heat, cum, false);
  EXPECT_NEAR(many[1], 0.6 * 0.2, 1e-6);
  EXPECT_EQ(many[3], -1.0f);
  const std::vector<float> one = posterior_heat(heat, cum, true);
  EXPECT_NEAR(one[0], 0.2 / (1 - pos), 1e-6);  // the unsearched cell's share rises
  EXPECT_GT(one[0], heat[0]);
}

TEST(Detection, PodsPerClass) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::SweepWidth;
  m.by_class = true;
  m.footprint_width_m = 100;
  m.width_by_class = {{"tree", 6}};
  const std::vector<uint8_t> cls = {0, 1, 255};
  const auto pods = cell_pods(m, 3, 40, cls, {"building", "tree"}, "heat.tif");
  EXPECT_NEAR(pods[0], pod_from_sweep_width(100 * class_detectability("building"), 40), 1e-12);
  EXPECT_NEAR(pods[1], pod_from_sweep_width(6, 40), 1e-12);
  EXPECT_NEAR(pods[2], pod_from_sweep_width(100 * class_detectability(""), 40), 1e-12);
  m.width_by_class = {{"rubble", 6}};
  try {
    cell_pods(m, 3, 40, cls, {"building", "tree"}, "heat.tif");
    FAIL() << "an unknown class was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("no class 'rubble'"), std::string::npos) << e.what();
  }
  m.width_by_class.clear();
  m.by_class = false;
  m.sweep_width_m = 30;
  EXPECT_NEAR(cell_pods(m, 3, 40, {}, {}, "h")[2], 1 - std::exp(-0.75), 1e-12);
}
