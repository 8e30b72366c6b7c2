// The planner registry (plan/PlannerRegistry.hpp): the product's list is consistent, and a
// planner registered from outside the library (ToyPlanner.cpp, one line) is reached through
// the same lookups as the built-in ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/Error.hpp"
#include "plan/Metrics.hpp"
#include "plan/PaperBench.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/RandomMaps.hpp"
#include "plan/Sorties.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

Fleet two_uavs(const HeatGraph& g) {
  Fleet f;
  for (const Cell& c : random_start_cells(g, 2, 3)) {
    Uav u;
    u.start = c;
    u.budget.max_length_cells = 40;
    f.uavs.push_back(u);
  }
  return f;
}

PlannerOptions quick() {
  PlannerOptions o;
  o.max_iterations = 20;
  return o;
}

}  // namespace

TEST(PlannerRegistry, NamesAreUniqueAndEveryPlannerIsConstructibleUnderItsName) {
  std::set<std::string> seen;
  for (const auto& e : planner_registry()) {
    EXPECT_TRUE(seen.insert(e.name).second) << e.name;
    EXPECT_FALSE(e.summary.empty()) << e.name;
    ASSERT_TRUE(e.make) << e.name;
    EXPECT_EQ(e.make()->name(), e.name);
    EXPECT_EQ(make_planner(e.name)->name(), e.name);
    EXPECT_EQ(find_planner(e.name), &e);
  }
  EXPECT_EQ(planner_names().size(), planner_registry().size());
}

TEST(PlannerRegistry, TheProductsPlannersInTheirOrder) {
  std::vector<std::string> product;
  for (const auto& n : planner_names())
    if (n != "toy") product.push_back(n);
  EXPECT_EQ(product, (std::vector<std::string>{"best", "zigzag", "greedy", "heuristic-greedy", "svrec", "lookahead"}));
  EXPECT_EQ(planner_names().front(), "best");  // the default --algorithm
  EXPECT_EQ(paper_planner_names(), (std::vector<std::string>{"zigzag", "greedy", "heuristic-greedy", "svrec"}));
  EXPECT_EQ(PaperBenchOptions{}.algorithms, paper_planner_names());
  EXPECT_EQ(paper_planner_list(), "zigzag, greedy, heuristic-greedy, svrec");
  EXPECT_EQ(find_planner("zigzag")->paper_name, "Zig-Zag");
  // Capabilities: only the optimiser is anytime, multi-threaded and has its own sortie search.
  EXPECT_TRUE(find_planner("best")->has(PlannerCapability::Anytime));
  EXPECT_TRUE(find_planner("best")->has(PlannerCapability::MultiThread));
  EXPECT_TRUE(bool(find_planner("best")->sorties));
  for (const char* n : {"zigzag", "greedy", "heuristic-greedy", "svrec", "lookahead"}) {
    EXPECT_FALSE(find_planner(n)->has(PlannerCapability::Anytime)) << n;
    EXPECT_FALSE(find_planner(n)->has(PlannerCapability::MultiThread)) << n;
    EXPECT_FALSE(bool(find_planner(n)->sorties)) << n;
  }
}

TEST(PlannerRegistry, HelpAndErrorListEveryRegisteredPlanner) {
  const std::string help = planners_help();
  try {
    make_planner("astar");
    FAIL() << "astar is not a planner";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("unknown algorithm 'astar' (known: " + planner_list() + ")"),
              std::string::npos)
        << e.what();
  }
  for (const auto& e : planner_registry()) {
    EXPECT_NE(help.find("  " + e.name + " "), std::string::npos) << e.name << "\n" << help;
    EXPECT_NE(help.find(e.summary), std::string::npos) << e.name;
    EXPECT_NE(planner_list().find(e.name), std::string::npos) << e.name;
  }
  EXPECT_NE(help.find("anytime"), std::string::npos) << help;
  EXPECT_EQ(std::count(help.begin(), help.end(), '\n'), long(planner_registry().size()));
}

TEST(PlannerRegistry, RefusesADuplicateNameAnEmptyNameAndAMissingFactory) {
  const size_t before = planner_registry().size();
  auto factory = [] { return make_planner("greedy"); };
  for (const PlannerEntry& bad : {PlannerEntry{"svrec", "again", factory, {}, "", nullptr},
                                  PlannerEntry{"", "nameless", factory, {}, "", nullptr},
                                  PlannerEntry{"no-factory", "none", nullptr, {}, "", nullptr}}) {
    try {
      register_planner(bad);
      FAIL() << "registered '" << bad.name << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Internal) << e.what();
    }
  }
  EXPECT_EQ(planner_registry().size(), before);
}

// ToyPlanner.cpp's one line: the toy is listed after the product's planners and planned
// with through make_planner(), like any other.
TEST(PlannerRegistry, APlannerRegisteredFromOutsideIsUsableThroughTheSameLookups) {
  ASSERT_NE(find_planner("toy"), nullptr);
  EXPECT_EQ(planner_names().back(), "toy");
  EXPECT_EQ(planner_names().front(), "best");  // registered later, the built-ins stay first
  EXPECT_TRUE(planner_entry("toy").has(PlannerCapability::Anytime));
  EXPECT_NE(planners_help().find("toy"), std::string::npos);
  EXPECT_NE(planner_list().find(", toy"), std::string::npos);
  const HeatGraph g = random_heat_graph(20, 20, MapKind::Clustered, 5);
  const Fleet f = two_uavs(g);
  const Plan toy = make_planner("toy")->plan(g, f, quick(), no_progress());
  EXPECT_EQ(toy.algorithm, "toy");
  EXPECT_TRUE(check_plan(g, f, toy).empty());
  const Plan greedy = make_planner("greedy")->plan(g, f, quick(), no_progress());
  EXPECT_EQ(compute_metrics(g, f, toy).total_reward, compute_metrics(g, f, greedy).total_reward);
  EXPECT_GT(compute_metrics(g, f, toy).total_reward, 0);
}

// Without a sortie search of its own, the toy is planned by plan_sorties() once on the
// n x K vehicles, like every planner registered that way; an unknown name is refused there too.
TEST(PlannerRegistry, SortiesUseARegisteredPlannerWithoutASortieSearch) {
  const HeatGraph g = random_heat_graph(20, 20, MapKind::Clustered, 7);
  Fleet f = two_uavs(g);
  for (auto& u : f.uavs) u.return_to_start = true;
  const Plan p = plan_sorties(g, f, 2, "toy", quick(), no_progress());
  EXPECT_EQ(p.algorithm, "toy");
  EXPECT_EQ(p.routes.size(), 4u);
  EXPECT_TRUE(check_plan(g, sortie_fleet(f, 2), p).empty());
  try {
    plan_sorties(g, f, 2, "astar", quick(), no_progress());
    FAIL() << "astar is not a planner";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("known: " + planner_list()), std::string::npos) << e.what();
  }
}
