// plan::validate(PlannerOptions) and plan::validate(PaperBenchOptions): the search limits
// shared by plan, run and the benchmarks, one rule each.
#include "plan/PlannerOptionsCheck.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "plan/PaperBench.hpp"
#include "support/TestSupport.hpp"
#include "core/ErrorContext.hpp"

using namespace heatcover;

namespace {
using test::usage_error;  // tests/support/TestSupport.hpp
}  // namespace

TEST(PlannerOptionsCheck, Limits) {
  plan::PlannerOptions o;
  EXPECT_NO_THROW(plan::validate(o));
  o.time_limit_s = 0;  // with --iterations, or the starting plans only
  EXPECT_NO_THROW(plan::validate(o));
  o.time_limit_s = -1;
  EXPECT_EQ(usage_error([&] { plan::validate(o); }), "plan: --time-limit must not be negative");
  o = {};
  o.time_limit_s = std::nan("");
  EXPECT_EQ(usage_error([&] { plan::validate(o); }), "plan: --time-limit must not be negative");
  o = {};
  o.max_iterations = -2;
  EXPECT_EQ(usage_error([&] {
    const ScopedStage bench("bench");
    plan::validate(o);
  }), "bench: --iterations must not be negative");
  o = {};
  o.box = 0;
  EXPECT_NE(usage_error([&] { plan::validate(o); }).find("--box must be an odd number"), std::string::npos);
  o = {};
  o.r_th = INFINITY;
  EXPECT_EQ(usage_error([&] { plan::validate(o); }), "plan: --r-th must be a number");
  o = {};
  o.exchange_every = -1;
  EXPECT_EQ(usage_error([&] {
    const ScopedStage bench("bench");
    plan::validate(o);
  }), "bench: --exchange-every must not be negative");
}

// bench paper takes the planner's rule for --time-limit (it had its own, "positive").
TEST(PlannerOptionsCheck, PaperBenchUsesTheSameRules) {
  plan::PaperBenchOptions o;
  EXPECT_NO_THROW(plan::validate(o));
  o.trials = 0;
  EXPECT_EQ(usage_error([&] { plan::validate(o); }), "bench: --trials must be between 1 and 100000");
  o = {};
  o.planner.time_limit_s = -2;
  EXPECT_EQ(usage_error([&] { plan::validate(o); }), "bench: --time-limit must not be negative");
  EXPECT_EQ(usage_error([&] { plan::run_paper_bench(o, no_progress()); }), "bench: --time-limit must not be negative");
  o = {};
  o.algorithms = {"svrec", "nosuch"};
  EXPECT_NE(usage_error([&] { plan::validate(o); }).find("unknown algorithm 'nosuch'"), std::string::npos);
}

// The optimiser's search must end: --time-limit 0 needs --iterations (else it would run
// until Ctrl-C); the one-pass planners take no time limit at all.
TEST(PlannerOptionsCheck, TheOptimisersSearchEnds) {
  plan::PlannerOptions o;
  o.time_limit_s = 0;
  EXPECT_NO_THROW(plan::validate(o, "svrec"));
  EXPECT_NE(usage_error([&] { plan::validate(o, "best"); }).find("--time-limit 0 without --iterations"),
            std::string::npos);
  o.max_iterations = 0;
  EXPECT_NO_THROW(plan::validate(o, "best"));
  plan::PaperBenchOptions p;
  p.algorithms = {"svrec", "best"};
  p.planner.time_limit_s = 0;
  EXPECT_NE(usage_error([&] { plan::validate(p); }).find("--time-limit 0"), std::string::npos);
}
