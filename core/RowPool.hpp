#pragma once
// Rows of work (rows of cells) spread over worker threads, with results handed back on
// the calling thread in row order, so that what is written does not depend on the number
// of threads. Each worker builds its own state (e.g. its own GDAL dataset handle: GDAL
// datasets are not thread-safe) with make_worker(w) on its own thread. Within a chunk or a
// range a worker's rows come in increasing order (it goes back only to take over work).
//
//   threads == 1: everything runs on the calling thread, row 0, 1, 2, ... (no thread).
//   Order::Chunks: chunks of `chunk_rows` rows are handed out in order; a worker waits
//     while its chunk would start more than `max_ahead_rows` rows past the last row
//     consumed, so at most that many results wait in memory (streamed outputs).
//   Order::Ranges: each worker starts with one contiguous range of rows and, when done,
//     takes the upper half of the largest range left (consecutive rows stay on one
//     worker: readers that keep the rows above and below re-read few rows).
//
// consume(row, result) and tick(rows_done) run on the calling thread only: progress is
// reported from there (tick may throw, e.g. Error(Interrupted) on Ctrl-C; it is called at
// least every 100 ms while waiting). The first exception of a worker, of consume or of
// tick stops every worker after its current row; run_rows joins them all and rethrows
// it. Workers also stop at cancel_requested() (Ctrl-C) before each row.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover {

struct RowPoolOptions {
  enum class Order { Chunks, Ranges };
  int threads = 1;
  Order order = Order::Chunks;
  int chunk_rows = 1;       // Chunks
  int max_ahead_rows = 0;   // Chunks: 0 = 4 chunks per thread
};

template <class Result>
void run_rows(int rows, const RowPoolOptions& options,
              const std::function<std::function<Result(int row)>(int worker)>& make_worker,
              const std::function<void(int row, Result& result)>& consume,
              const std::function<void(int rows_done)>& tick) {
  if (rows <= 0) return;
  const int threads = std::max(1, std::min(options.threads, rows));
  if (threads == 1) {
    std::function<Result(int)> work = make_worker(0);
    for (int r = 0; r < rows; ++r) {
      Result res = work(r);
      consume(r, res);
      tick(r + 1);
    }
    return;
  }
  const int chunk = std::max(1, options.chunk_rows);
  const int ahead = options.max_ahead_rows > 0 ? std::max(options.max_ahead_rows, chunk)
                                               : 4 * chunk * threads;
  struct Range {
    int next = 0, end = 0;
  };
  std::mutex mutex;
  std::condition_variable worker_cv, main_cv;
  std::map<int, Result> ready;
  std::exception_ptr error;
  bool stop = false;
  int consumed = 0;   // rows consumed (all rows below it)
  int done = 0;       // rows computed
  int next_chunk = 0;
  int finished_workers = 0;
  std::vector<Range> ranges(static_cast<size_t>(threads));
  if (options.order == RowPoolOptions::Order::Ranges)
    for (int w = 0; w < threads; ++w)
      ranges[size_t(w)] = {int((long long)rows * w / threads), int((long long)rows * (w + 1) / threads)};

  // Under the lock: the next row of worker w, or -1 when there is none (or on stop).
  auto next_row = [&](int w, std::unique_lock<std::mutex>& lock) -> int {
    if (options.order == RowPoolOptions::Order::Ranges) {
      Range& mine = ranges[size_t(w)];
      if (mine.next >= mine.end) {
        int victim = -1, most = 1;
        for (int v = 0; v < threads; ++v)
          if (ranges[size_t(v)].end - ranges[size_t(v)].next > most) {
            most = ranges[size_t(v)].end - ranges[size_t(v)].next;
            victim = v;
          }
        if (victim < 0) return -1;
        Range& theirs = ranges[size_t(victim)];
        const int mid = theirs.next + (theirs.end - theirs.next) / 2;
        mine = {mid, theirs.end};
        theirs.end = mid;
      }
      return stop ? -1 : mine.next++;
    }
    // Chunks: the rest of the worker's chunk, else the next chunk, once the consumer is
    // close enough.
    Range& mine = ranges[size_t(w)];
    if (mine.next < mine.end) return stop ? -1 : mine.next++;
    while (!stop && next_chunk * chunk < rows && next_chunk * chunk >= consumed + ahead)
      worker_cv.wait(lock);
    if (stop || next_chunk * chunk >= rows) return -1;
    const int first = next_chunk++ * chunk;
    mine = {first + 1, std::min(rows, first + chunk)};
    return first;
  };

  auto worker_main = [&](int w) {
    try {
      std::function<Result(int)> work = make_worker(w);
      for (;;) {
        int row;
        {
          std::unique_lock<std::mutex> lock(mutex);
          row = next_row(w, lock);
        }
        if (row < 0 || cancel_requested()) break;
        Result res = work(row);
        std::lock_guard<std::mutex> lock(mutex);
        ready.emplace(row, std::move(res));
        ++done;
        main_cv.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
      worker_cv.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++finished_workers;
    main_cv.notify_one();
  };

  std::vector<std::thread> pool;
  // Joins the workers however the calling thread leaves (an exception of consume/tick).
  struct Joiner {
    std::vector<std::thread>& pool;
    std::mutex& mutex;
    bool& stop;
    std::condition_variable& cv;
    ~Joiner() {
      {
        std::lock_guard<std::mutex> lock(mutex);
        stop = true;
      }
      cv.notify_all();
      for (auto& t : pool)
        if (t.joinable()) t.join();
    }
  } joiner{pool, mutex, stop, worker_cv};
  pool.reserve(size_t(threads));
  // Workers name the caller's stage in their errors and log lines.
  for (int w = 0; w < threads; ++w) pool.emplace_back(carry_stages(worker_main), w);

  int reported = -1;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    main_cv.wait_for(lock, std::chrono::milliseconds(100), [&] {
      return error || (!ready.empty() && ready.begin()->first == consumed) || finished_workers == threads;
    });
    if (error) break;
    // One row at a time, ticking after each: while the workers outpace the consumer the
    // next row is always ready, and progress (and Ctrl-C) must still be seen per row.
    while (!ready.empty() && ready.begin()->first == consumed) {
      auto node = ready.extract(ready.begin());
      lock.unlock();
      consume(node.key(), node.mapped());
      lock.lock();
      ++consumed;
      worker_cv.notify_all();
      const int d = done;
      lock.unlock();
      tick(d);
      reported = d;
      lock.lock();
    }
    const int d = done;
    const bool all_done = consumed == rows;
    const bool workers_gone = finished_workers == threads;
    lock.unlock();
    if (d != reported || !all_done) {
      tick(d);
      reported = d;
    }
    if (all_done) break;
    if (workers_gone) {
      std::lock_guard<std::mutex> relock(mutex);
      if (!error && !(!ready.empty() && ready.begin()->first == consumed)) break;  // stopped early
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  worker_cv.notify_all();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  // Workers stopped before every row was done: only Ctrl-C does that; tick reports it.
  if (consumed < rows) {
    tick(done);
    fail(ExitCode::Interrupted, "", "interrupted");
  }
}

}  // namespace heatcover
