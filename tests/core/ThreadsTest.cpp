// core/Threads (--threads parsing, GDAL_NUM_THREADS default) and core/RowPool (rows on
// worker threads, results in row order, errors and Ctrl-C stop every worker).
#include "core/Threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <set>
#include <thread>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/RowPool.hpp"

using namespace heatcover;

namespace {

// GDAL_NUM_THREADS set for the scope of a test (environment and --config value).
struct EnvThreads {
  explicit EnvThreads(const char* v) {
    if (v) ::setenv("GDAL_NUM_THREADS", v, 1);
    else ::unsetenv("GDAL_NUM_THREADS");
    set_gdal_num_threads("");
  }
  ~EnvThreads() {
    ::unsetenv("GDAL_NUM_THREADS");
    set_gdal_num_threads("");
  }
};

ExitCode code_of(const std::string& text) {
  try {
    parse_threads(text);
  } catch (const Error& e) {
    return e.code();
  }
  return ExitCode::Ok;
}

}  // namespace

TEST(ParseThreads, NumbersAndAllCpus) {
  EnvThreads env(nullptr);
  EXPECT_EQ(parse_threads("1"), 1);
  EXPECT_EQ(parse_threads("3"), 3);
  EXPECT_GE(available_cpus(), 1);
  EXPECT_EQ(parse_threads("ALL_CPUS"), available_cpus());
  EXPECT_EQ(parse_threads("all_cpus"), available_cpus());
  EXPECT_EQ(parse_threads(""), available_cpus());  // the default without GDAL_NUM_THREADS
}

TEST(ParseThreads, BadValuesAreUsageErrors) {
  EnvThreads env(nullptr);
  for (const char* bad : {"0", "-3", "abc", "2x", " 2", "1.5", "100000", "+2"})
    EXPECT_EQ(code_of(bad), ExitCode::Usage) << bad;
  try {
    const ScopedStage classify("classify");  // the caller's stage names the error
    parse_threads("0");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.stage(), "classify");
    EXPECT_NE(e.message().find("--threads '0'"), std::string::npos) << e.message();
  }
}

TEST(ParseThreads, DefaultFollowsGdalNumThreads) {
  {
    EnvThreads env("1");
    EXPECT_EQ(parse_threads(""), 1);
    EXPECT_EQ(parse_threads("4"), 4);  // an explicit --threads wins
  }
  {
    EnvThreads env("ALL_CPUS");
    EXPECT_EQ(parse_threads(""), available_cpus());
  }
  {
    EnvThreads env("2");
    set_gdal_num_threads("5");  // --config GDAL_NUM_THREADS 5 comes before the environment
    EXPECT_EQ(parse_threads(""), 5);
  }
  {
    EnvThreads env("lots");
    try {
      parse_threads("");
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Usage);
      EXPECT_NE(e.message().find("GDAL_NUM_THREADS 'lots'"), std::string::npos) << e.message();
    }
  }
}

namespace {

// Runs rows 0..rows-1 squaring the row on `threads` workers; returns the consumed order.
std::vector<int> squares(int rows, RowPoolOptions o, std::set<std::thread::id>* ids = nullptr,
                         std::vector<std::vector<int>>* per_worker = nullptr) {
  std::vector<int> consumed;
  std::mutex m;
  if (per_worker) per_worker->assign(size_t(std::max(1, o.threads)), {});
  run_rows<long long>(
      rows, o,
      [&](int w) -> std::function<long long(int)> {
        return [&, w](int r) {
          std::lock_guard<std::mutex> lock(m);
          if (ids) ids->insert(std::this_thread::get_id());
          if (per_worker) (*per_worker)[size_t(w)].push_back(r);
          return static_cast<long long>(r) * r;
        };
      },
      [&](int r, long long& v) {
        EXPECT_EQ(v, static_cast<long long>(r) * r);
        consumed.push_back(r);
      },
      [](int) {});
  return consumed;
}

}  // namespace

TEST(RowPool, ResultsComeInRowOrderForEveryPolicy) {
  std::vector<int> expected(57);
  for (int i = 0; i < 57; ++i) expected[size_t(i)] = i;
  for (auto order : {RowPoolOptions::Order::Chunks, RowPoolOptions::Order::Ranges})
    for (int t : {1, 2, 3, 8, 100}) {
      RowPoolOptions o;
      o.threads = t;
      o.order = order;
      o.chunk_rows = 4;
      std::vector<std::vector<int>> per_worker;
      EXPECT_EQ(squares(57, o, nullptr, &per_worker), expected) << t;
      // Every row exactly once; with chunks, each worker's rows increase.
      std::vector<int> all;
      for (const auto& rows : per_worker) {
        if (order == RowPoolOptions::Order::Chunks) {
          for (size_t i = 1; i < rows.size(); ++i) EXPECT_LT(rows[i - 1], rows[i]);
        }
        all.insert(all.end(), rows.begin(), rows.end());
      }
      std::sort(all.begin(), all.end());
      EXPECT_EQ(all, expected);
    }
}

TEST(RowPool, OneThreadRunsOnTheCallingThread) {
  std::set<std::thread::id> ids;
  RowPoolOptions o;
  squares(10, o, &ids);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
}

TEST(RowPool, RangesKeepConsecutiveRowsOnOneWorker) {
  RowPoolOptions o;
  o.threads = 3;
  o.order = RowPoolOptions::Order::Ranges;
  std::vector<std::vector<int>> per_worker;
  squares(90, o, nullptr, &per_worker);
  // Breaks in a worker's sequence happen only when it takes over half of another range.
  int jumps = 0;
  for (const auto& rows : per_worker)
    for (size_t i = 1; i < rows.size(); ++i) jumps += rows[i] != rows[i - 1] + 1;
  EXPECT_LE(jumps, 3 * 8);
}

TEST(RowPool, ChunksBoundTheRowsWaitingToBeConsumed) {
  RowPoolOptions o;
  o.threads = 3;
  o.chunk_rows = 2;
  o.max_ahead_rows = 6;
  std::atomic<int> consumed{0};
  std::atomic<int> worst{0};
  run_rows<int>(
      200, o,
      [&](int) -> std::function<int(int)> {
        return [&](int r) {
          const int ahead = r - consumed.load();
          int w = worst.load();
          while (ahead > w && !worst.compare_exchange_weak(w, ahead)) {
          }
          return r;
        };
      },
      [&](int r, int&) {
        if (r % 7 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a slow writer
        consumed = r + 1;
      },
      [](int) {});
  EXPECT_EQ(consumed.load(), 200);
  EXPECT_LT(worst.load(), 6 + 2);  // a chunk starts at most max_ahead rows ahead
}

TEST(RowPool, AWorkerErrorStopsEveryWorkerAndIsRethrown) {
  for (auto order : {RowPoolOptions::Order::Chunks, RowPoolOptions::Order::Ranges}) {
    RowPoolOptions o;
    o.threads = 3;
    o.order = order;
    std::atomic<int> computed{0};
    try {
      run_rows<int>(
          10000, o,
          [&](int) -> std::function<int(int)> {
            return [&](int r) {
              ++computed;
              if (r == 5) fail(ExitCode::Input, "tile", "x.tif", "cannot read pixels");
              std::this_thread::sleep_for(std::chrono::microseconds(200));
              return r;
            };
          },
          [](int, int&) {}, [](int) {});
      FAIL() << "no exception";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Input);
      EXPECT_EQ(e.message(), "cannot read pixels");
    }
    EXPECT_LT(computed.load(), 10000);
  }
}

TEST(RowPool, ErrorsOfTheWorkerSetupAndOfTheConsumerPropagate) {
  RowPoolOptions o;
  o.threads = 2;
  EXPECT_THROW(run_rows<int>(
                   10, o,
                   [&](int w) -> std::function<int(int)> {
                     if (w == 1) fail(ExitCode::Input, "tile", "x.tif", "cannot open");
                     return [](int r) { return r; };
                   },
                   [](int, int&) {}, [](int) {}),
               Error);
  EXPECT_THROW(run_rows<int>(
                   10, o, [&](int) -> std::function<int(int)> { return [](int r) { return r; }; },
                   [](int r, int&) {
                     if (r == 3) fail(ExitCode::Output, "tile", "out.gpkg", "disk full");
                   },
                   [](int) {}),
               Error);
}

TEST(RowPool, CancelStopsTheWorkersAndTheTickReportsIt) {
  for (int t : {1, 3}) {
    reset_cancel();
    RowPoolOptions o;
    o.threads = t;
    std::atomic<int> computed{0};
    try {
      run_rows<int>(
          100000, o,
          [&](int) -> std::function<int(int)> {
            return [&](int r) {
              if (++computed == 20) request_cancel();
              return r;
            };
          },
          [](int, int&) {},
          [](int) {
            if (cancel_requested()) fail(ExitCode::Interrupted, "tile", "", "interrupted");
          });
      FAIL() << "not interrupted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Interrupted);
    }
    EXPECT_LT(computed.load(), 100000);
    reset_cancel();
  }
}

TEST(RowPool, ASlowConsumerStillTicksAfterEveryRowAndSeesCancel) {
  // Workers faster than the consumer: the next row is always ready, yet progress (and so
  // Ctrl-C) must be seen after every consumed row, not only at the end.
  reset_cancel();
  RowPoolOptions o;
  o.threads = 3;
  o.chunk_rows = 2;
  int consumed = 0, ticks = 0;
  try {
    run_rows<int>(
        400, o, [&](int) -> std::function<int(int)> { return [](int r) { return r; }; },
        [&](int, int&) {
          std::this_thread::sleep_for(std::chrono::microseconds(300));
          if (++consumed == 20) request_cancel();
        },
        [&](int) {
          ++ticks;
          if (cancel_requested()) fail(ExitCode::Interrupted, "tile", "", "interrupted");
        });
    FAIL() << "not interrupted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Interrupted);
  }
  reset_cancel();
  EXPECT_EQ(consumed, 20);
  EXPECT_GE(ticks, 20);
}
