// pipeline::validate(RunOptions): every check `run` makes before any work, as a library
// call; the stages' own checks come with run's name, and run_mission writes nothing.
#include "pipeline/RunMission.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/Error.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {

pipeline::RunOptions options() {
  pipeline::RunOptions o;
  o.image = "/nonexistent/scene.tif";
  o.output_dir = "/nonexistent/mission";
  o.classify.model_in = "model.yml";
  o.plan.endurance = {heatcover::Budget{heatcover::Budget::Kind::Length, 8000}};
  return o;
}

std::string usage_error(const pipeline::RunOptions& o) { return test::usage_error([&] { pipeline::validate(o); }); }

}  // namespace

TEST(RunMissionValidate, EveryStagesChecksUnderRunsName) {
  EXPECT_NO_THROW(pipeline::validate(options()));
  auto o = options();
  o.output_dir.clear();
  EXPECT_EQ(usage_error(o), "run: no output folder given (-o DIR)");
  o = options();
  o.classify.grid.cell_size_m = 0;
  EXPECT_EQ(usage_error(o).rfind("run: --cell-size must be positive", 0), 0u);
  o = options();
  o.classify.features.max_pixels_per_cell = 500;
  EXPECT_EQ(usage_error(o), "run: --max-pixels-per-cell must be from 1 to 128, or 0 for every pixel");
  o = options();
  o.cells_max_pixels_per_cell = 500;
  EXPECT_EQ(usage_error(o), "run: --max-pixels-per-cell must be from 1 to 128, or 0 for the default");
  o = options();
  o.classify.svm.folds = 1;
  EXPECT_EQ(usage_error(o), "run: --folds must be between 2 and 20");
  o = options();
  o.plan.planner.time_limit_s = -1;
  EXPECT_EQ(usage_error(o), "run: --time-limit must not be negative");
  o = options();
  o.plan.endurance.clear();
  EXPECT_EQ(usage_error(o).rfind("run: --endurance is required", 0), 0u);
  o = options();
  o.export_options.amsl = true;
  EXPECT_EQ(usage_error(o), "run: --amsl needs --dem FILE (ground elevation raster)");
  o = options();
  o.export_options.end = out::MissionEnd::Rtl;
  o.plan.return_to_launch = false;
  EXPECT_EQ(usage_error(o).rfind("run: --end rtl with --no-return", 0), 0u);
}

TEST(RunMissionValidate, RunMissionRefusesBeforeAnyWork) {
  const std::string dir = test::temp_dir("run-validate");
  auto o = options();
  o.output_dir = dir + "/mission";
  o.plan.sorties = 0;
  try {
    pipeline::run_mission(o, no_progress());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_STREQ(e.what(), "run: --sorties must be 1 or more");
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
}
