// core/ErrorContext: the stage that fail() and the log name comes from the scopes open on
// the calling thread, and worker threads carry the stage of the thread that started them.
#include "core/ErrorContext.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/RowPool.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {
// what() of the Error that fn throws, "" when it throws none.
template <class F>
std::string error_of(F fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ErrorContext, DefaultWhenNoStageIsOpen) {
  EXPECT_FALSE(stage_open());
  EXPECT_EQ(current_stage(), "heatcover");
  EXPECT_EQ(error_of([] { fail(ExitCode::Data, "a.tif", "empty"); }), "heatcover: a.tif: empty");
}

TEST(ErrorContext, InnermostScopeNamesTheError) {
  const ScopedStage outer("run");
  EXPECT_EQ(current_stage(), "run");
  {
    const ScopedStage inner("classify");
    EXPECT_EQ(current_stage(), "classify");
    try {
      fail(ExitCode::Data, "labels.gpkg", "field 'class' not found");
      ADD_FAILURE() << "fail() returned";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "classify: labels.gpkg: field 'class' not found");
      EXPECT_EQ(e.stage(), "classify");
      EXPECT_EQ(e.path(), "labels.gpkg");
      EXPECT_EQ(e.code(), ExitCode::Data);
    }
  }
  EXPECT_EQ(current_stage(), "run");
  EXPECT_EQ(error_of([] { fail(ExitCode::Usage, "", "bad option"); }), "run: bad option");
}

TEST(ErrorContext, ExplicitStageStillWins) {
  const ScopedStage scope("plan");
  EXPECT_EQ(error_of([] { fail(ExitCode::Data, "record", "m.sqlite", "locked"); }), "record: m.sqlite: locked");
}

TEST(ErrorContext, ScopesArePoppedWhenAnExceptionUnwindsThem) {
  {
    const ScopedStage outer("tile");
    EXPECT_THROW(
        {
          const ScopedStage a("classify");
          const ScopedStage b("plan");
          throw std::runtime_error("boom");
        },
        std::runtime_error);
    EXPECT_EQ(current_stage(), "tile");
    // The Error names the stage open where it was thrown, not where it was caught.
    std::string caught;
    try {
      const ScopedStage inner("export");
      fail(ExitCode::Output, "a.plan", "exists");
    } catch (const Error& e) {
      caught = e.what();
    }
    EXPECT_EQ(caught, "export: a.plan: exists");
    EXPECT_EQ(current_stage(), "tile");
  }
  EXPECT_FALSE(stage_open());
}

TEST(ErrorContext, DefaultStageAppliesOnlyWithoutAnOpenStage) {
  {
    const DefaultStage d("classify");
    EXPECT_EQ(current_stage(), "classify");
    {
      const DefaultStage nested("geo");
      EXPECT_EQ(current_stage(), "classify");
    }
    EXPECT_EQ(current_stage(), "classify");
  }
  EXPECT_FALSE(stage_open());
  const ScopedStage scope("run");
  {
    const DefaultStage d("classify");
    EXPECT_EQ(current_stage(), "run");
  }
  EXPECT_EQ(current_stage(), "run");
}

TEST(ErrorContext, ThreadsStartWithoutAStage) {
  const ScopedStage scope("plan");
  std::string seen;
  std::thread t([&] { seen = current_stage(); });
  t.join();
  EXPECT_EQ(seen, "heatcover");
}

TEST(ErrorContext, CarryStagesTakesTheSpawningStageIntoAThread) {
  const ScopedStage scope("plan");
  std::string seen, error, after;
  std::thread t(carry_stages([&](const std::string& path) {
                  seen = current_stage();
                  error = error_of([&] { fail(ExitCode::Infeasible, path, "no cell reachable"); });
                }),
                std::string("heat.tif"));
  t.join();
  EXPECT_EQ(seen, "plan");
  EXPECT_EQ(error, "plan: heat.tif: no cell reachable");
  // The worker's stages are its own: a scope opened there does not leak back.
  std::thread u(carry_stages([&] {
    { const ScopedStage inner("export"); }
    after = current_stage();
  }));
  u.join();
  EXPECT_EQ(after, "plan");
  EXPECT_EQ(current_stage(), "plan");
}

TEST(ErrorContext, CarryStagesRestoresTheRunningThreadsOwnStages) {
  std::function<void()> task;
  {
    const ScopedStage scope("classify");
    task = carry_stages([] { EXPECT_EQ(current_stage(), "classify"); });
  }
  const ScopedStage mine("render");
  task();  // on this thread, under the captured stage...
  EXPECT_EQ(current_stage(), "render");  // ...and this thread's own stage afterwards
}

TEST(ErrorContext, RowPoolWorkersNameTheCallersStage) {
  const ScopedStage scope("classify");
  RowPoolOptions o;
  o.threads = 3;
  std::vector<std::string> stages(12);
  run_rows<int>(
      12, o,
      [&](int) {
        return [&](int row) {
          stages[size_t(row)] = current_stage();
          return row;
        };
      },
      [](int, int&) {}, [](int) {});
  for (const auto& s : stages) EXPECT_EQ(s, "classify");

  const std::string what = error_of([&] {
    run_rows<int>(
        12, o,
        [&](int) {
          return [&](int row) -> int {
            if (row == 7) fail(ExitCode::Data, "image.tif", "row 7 unreadable");
            return row;
          };
        },
        [](int, int&) {}, [](int) {});
  });
  EXPECT_EQ(what, "classify: image.tif: row 7 unreadable");
}

TEST(ErrorContext, AtomicOutputCommitNamesTheStageItWasOpenedIn) {
  const std::string dir = test::temp_dir("error_context");
  const std::string missing = dir + "/missing-folder/out.txt";
  EXPECT_EQ(error_of([&] {
              const ScopedStage scope("export");
              AtomicOutput o(missing, false);
            }),
            "export: " + missing + ": folder '" + dir + "/missing-folder' does not exist");
  // Committed later under another stage: the error still belongs to the stage that opened it.
  const std::string target = dir + "/out.txt";
  std::unique_ptr<AtomicOutput> out;
  {
    const ScopedStage scope("export");
    out = std::make_unique<AtomicOutput>(target, true);
  }
  const ScopedStage later("run");
  EXPECT_EQ(error_of([&] { out->commit(); }), "export: " + target + ": nothing was written to the temporary file");
  EXPECT_EQ(current_stage(), "run");
}

TEST(ErrorContext, ScopedPathNamesTheInnermostFile) {
  EXPECT_FALSE(path_open());
  EXPECT_EQ(current_path(), "");
  const ScopedStage stage("export");
  EXPECT_EQ(error_of([] { fail_here(ExitCode::Data, "no routes"); }), "export: no routes");
  {
    const ScopedPath outer("mission.gpkg");
    EXPECT_TRUE(path_open());
    EXPECT_EQ(error_of([] { fail_here(ExitCode::Data, "no mission 3"); }), "export: mission.gpkg: no mission 3");
    {
      const ScopedPath inner("routes.geojson");
      EXPECT_EQ(current_path(), "routes.geojson");
      try {
        fail_here(ExitCode::Data, "feature 2: property 'uav' is missing");
        ADD_FAILURE() << "fail_here() returned";
      } catch (const Error& e) {
        EXPECT_EQ(e.stage(), "export");
        EXPECT_EQ(e.path(), "routes.geojson");
        EXPECT_EQ(e.code(), ExitCode::Data);
        EXPECT_EQ(e.message(), "feature 2: property 'uav' is missing");
      }
    }
    EXPECT_EQ(current_path(), "mission.gpkg");
    // fail() with its own path is unaffected by the open one.
    EXPECT_EQ(error_of([] { fail(ExitCode::Input, "heat.tif", "no such file"); }), "export: heat.tif: no such file");
  }
  EXPECT_FALSE(path_open());
}

TEST(ErrorContext, ScopedPathIsPoppedWhenAnExceptionUnwindsIt) {
  const ScopedPath outer("vehicle.ini");
  EXPECT_EQ(error_of([] {
              const ScopedPath inner("positions.csv");
              fail_here(ExitCode::Data, "feature 1: field 'uav' is empty");
            }),
            "heatcover: positions.csv: feature 1: field 'uav' is empty");
  EXPECT_EQ(current_path(), "vehicle.ini");
  EXPECT_THROW(
      {
        const ScopedPath a("a.csv");
        const ScopedPath b("b.csv");
        throw std::runtime_error("boom");
      },
      std::runtime_error);
  EXPECT_EQ(current_path(), "vehicle.ini");
}

TEST(ErrorContext, CarryStagesTakesTheOpenPathIntoAThread) {
  std::string seen_path, error, after, bare;
  {
    const ScopedStage stage("plan");
    const ScopedPath path("track.gpx");
    std::thread t(carry_stages([&] {
      seen_path = current_path();
      error = error_of([] { fail_here(ExitCode::Crs, "cannot transform a track point"); });
      { const ScopedPath inner("other.gpx"); }
      after = current_path();
    }));
    t.join();
    std::thread u([&] { bare = current_path(); });  // without carry_stages: no path
    u.join();
    EXPECT_EQ(current_path(), "track.gpx");
  }
  EXPECT_EQ(seen_path, "track.gpx");
  EXPECT_EQ(error, "plan: track.gpx: cannot transform a track point");
  EXPECT_EQ(after, "track.gpx");
  EXPECT_EQ(bare, "");
  // The running thread's own paths come back after a carried task ran on it.
  std::function<void()> task;
  {
    const ScopedPath captured("record.gpkg");
    task = carry_stages([] { EXPECT_EQ(current_path(), "record.gpkg"); });
  }
  const ScopedPath mine("routes.geojson");
  task();
  EXPECT_EQ(current_path(), "routes.geojson");
}
