#include "geo/Tiler.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "core/RowPool.hpp"
#include "geo/CellLayer.hpp"
#include "geo/CellStats.hpp"
#include "geo/StdinRaster.hpp"

namespace heatcover::geo {

void validate(const TileOptions& options) {
  validate(options.grid);
  validate(options.read);
}

TileResult tile_image(const TileOptions& options, const ProgressFn& progress) {
  const ScopedStage stage("tile");
  validate(options);
  TileResult result;
  // The output target is checked before any pixel is read (CellLayerWriter refuses an
  // existing file without --overwrite), so a refusal is immediate.
  check_writable_target(options.output, options.overwrite);
  const StdinRaster input(options.image);
  result.info = describe_raster(input.path(), options.grid, options.read);
  if (options.image == "-") result.info.path = "-";
  const CellGrid& grid = result.info.grid;
  CellPixelReader reader(input.path(), grid, options.read);
  const int bands = reader.band_count();
  std::vector<CellFieldDef> fields = {{"valid_fraction", CellFieldDef::Type::Real}};
  for (int b = 1; b <= bands; ++b) {
    fields.push_back({"b" + std::to_string(b) + "_mean", CellFieldDef::Type::Real});
    fields.push_back({"b" + std::to_string(b) + "_std", CellFieldDef::Type::Real});
  }
  CellLayerOptions lo;
  lo.path = options.output;
  lo.format = options.format;
  lo.creation_options = options.creation_options;
  lo.overwrite = options.overwrite;
  CellLayerWriter writer(lo, grid, fields);
  result.driver = writer.driver();

  // Rows of cells are read and reduced on `threads` workers, each with its own reader
  // (its own GDAL dataset handle), and written here in row order: the output does not
  // depend on the thread count. Worker 0 uses the reader opened above.
  const int threads = std::max(1, std::min(options.threads, grid.rows));
  log_debug(std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
  using RowStats = std::vector<CellStats>;
  RowPoolOptions pool;
  pool.threads = threads;
  pool.order = RowPoolOptions::Order::Chunks;
  pool.chunk_rows = 2;
  std::vector<CellValue> values(fields.size());
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Clock::duration writing{};  // on this thread: the serial part when threads > 1
  report_progress(progress, 0.0, "tiling");
  run_rows<RowStats>(
      grid.rows, pool,
      [&](int worker) -> std::function<RowStats(int)> {
        std::shared_ptr<CellPixelReader> own;
        CellPixelReader* r = &reader;
        if (worker > 0) {
          own = std::make_shared<CellPixelReader>(input.path(), grid, options.read);
          r = own.get();
        }
        return [r, own, &grid](int row) {
          const CellRowPixels px = r->read_row(row);
          RowStats stats(size_t(grid.cols));
          for (int col = 0; col < grid.cols; ++col) stats[size_t(col)] = cell_stats(px, col);
          return stats;
        };
      },
      [&](int row, RowStats& stats) {
        const auto tw = Clock::now();
        for (int col = 0; col < grid.cols; ++col) {
          const CellStats& s = stats[size_t(col)];
          values[0] = s.valid_fraction;
          for (int b = 0; b < bands; ++b) {
            if (s.valid_count > 0) {
              values[1 + 2 * b] = s.mean[b];
              values[2 + 2 * b] = s.stddev[b];
            } else {
              values[1 + 2 * b] = std::monostate{};
              values[2 + 2 * b] = std::monostate{};
            }
          }
          writer.write_cell(row, col, values);
          if (s.valid_count > 0) ++result.cells_with_data;
        }
        writing += Clock::now() - tw;
      },
      [&](int rows_done) { report_progress(progress, 0.98 * rows_done / grid.rows, "tiling"); });
  char timing[160];
  std::snprintf(timing, sizeof timing, "%d rows of cells read and reduced in %.2f s; %.2f s of it writing cells on the main thread",
                grid.rows, std::chrono::duration<double>(Clock::now() - t0).count(),
                std::chrono::duration<double>(writing).count());
  log_debug(timing);
  // A grid without one valid pixel is almost always a wrong no-data value or an empty
  // export; refuse it rather than hand on a grid that classify and plan cannot use.
  // A shard's window (--srcwin, --projwin) at the edge of a scene may hold no data: its
  // cells are written all the same (valid_fraction 0).
  if (result.cells_with_data == 0 && !options.grid.placement.has_window())
    fail(ExitCode::Data, options.image,
         "every pixel is no-data or transparent (check the no-data value: gdalinfo -stats)");
  writer.commit();
  result.cells = writer.cells_written();
  report_progress(progress, 1.0, "done");
  return result;
}

}  // namespace heatcover::geo
