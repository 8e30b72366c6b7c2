#pragma once
// Shared checks of the robustness suite: run the real binary under `timeout`, and verify
// that a refused input gives the documented exit code, one ERROR line naming the file and
// the problem, no signal, no sanitizer report, and no created or changed file.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "support/TestSupport.hpp"

namespace heatcover::test {

// No check here depends on how fast the machine is: a run is bounded only by a kill
// timeout (kHangTimeoutS, far beyond any expected run on a loaded 2-core machine or under
// the sanitizers), and a killed run is reported as a hang. Speed lives in BENCHMARKS.md.
constexpr int kHangTimeoutS = 300;

struct BoundedRun {
  RunResult r;
  int kill_after_s = 0;
  bool timed_out() const { return r.exit_code == 124 || r.exit_code == 137; }
};

// heatcover with args under `timeout -s KILL <kill_after_s>` (shell_prefix goes before, e.g. "cd D &&").
BoundedRun run_bounded(const std::vector<std::string>& args, const std::string& shell_prefix = "",
                       int kill_after_s = kHangTimeoutS);

// Name -> size:hash of every file under dir (recursively), to detect created/changed files.
std::map<std::string, std::string> folder_state(const std::string& dir);

// The checks every run shares: not killed as a hang, no signal, no sanitizer report.
::testing::AssertionResult finished_cleanly(const BoundedRun& run);

// A refused input: exit `code`, exactly one "ERROR:" line on stderr, containing every
// word of `words` (case-insensitive).
::testing::AssertionResult refused(const BoundedRun& run, int code, const std::vector<std::string>& words);

// Runs args in a folder and checks refusal plus: no file in `dir` created or changed.
::testing::AssertionResult refused_without_trace(const std::string& dir, const std::vector<std::string>& args,
                                                 int code, const std::vector<std::string>& words);

// Runs args and checks success (exit 0), not killed as a hang.
::testing::AssertionResult succeeds(const std::vector<std::string>& args);

// True when `heatcover <command> --help` lists the option.
bool command_has_option(const std::string& command, const std::string& option);

// The bundled Haiti sample (UTM 18N, 515 x 403 px of 5 m, 4 bands) and its labels.
std::string sample_image();
std::string sample_labels();

// Synthetic rasters, made with GDAL at test time.
struct RasterSpec {
  int width = 100, height = 100, bands = 3;
  std::string type = "Byte";                     // GDAL data type name
  std::vector<double> geotransform = {792988, 5, 0, 2050382, 0, -5};  // over the Haiti sample
  std::string srs = "EPSG:32618";               // "" = none
  bool has_nodata = false;
  double nodata = 0;
  double fill = 100;                             // every pixel
  bool set_geotransform = true;
  std::vector<std::string> options;              // creation options
};
void make_raster(const std::string& path, const RasterSpec& spec);

// A heat raster (Float32 band 1, no-data -1) with one value per cell, row-major.
void make_heat(const std::string& path, int rows, int cols, const std::vector<float>& heat,
               const std::vector<double>& geotransform = {792988, 40, 0, 2050382, 0, -40},
               const std::string& srs = "EPSG:32618");
// A valid heat raster over the Haiti sample with a simple pattern.
void make_good_heat(const std::string& path, int rows = 20, int cols = 20);

void write_text(const std::string& path, const std::string& text);

}  // namespace heatcover::test
