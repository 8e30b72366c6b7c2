// Ctrl-C (SIGINT) and SIGTERM during a long command: exit 130 promptly, no temporary file
// left, the previous output (replaced only with --overwrite) intact.
// "Promptly" is a ratio measured in the same run, never absolute seconds: the signal is sent
// once the command has shown 10% progress, after `before_s`; finishing would take about
// 9 x before_s more, so a command that honours the signal ends in well under 2 x before_s
// (kLatencyRatio). A loaded machine slows both figures alike. The latencies themselves are
// benchmarks (BENCHMARKS.md, "Peak memory and interrupt latency"; scripts/bench-large).
// SIGKILL during mission-record writes: scripts/kill-loop (a short loop runs here).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

constexpr double kLatencyRatio = 2.0;

struct Interrupted {
  int exit_code = -1;
  double before_s = -1;   // from the start to the signal (10% progress shown)
  double latency_s = -1;  // from the signal to the end of the process
  std::string err;
};

// The latency as a share of the time the command had run: < kLatencyRatio when it stopped.
::testing::AssertionResult stopped_promptly(const Interrupted& r) {
  if (r.before_s <= 0 || r.latency_s < 0)
    return ::testing::AssertionFailure() << "no timing recorded; stderr: " << r.err;
  if (r.latency_s >= kLatencyRatio * r.before_s)
    return ::testing::AssertionFailure() << "ended " << r.latency_s << " s after the signal, more than "
                                         << kLatencyRatio << " x the " << r.before_s
                                         << " s it had run (it did not stop, it finished); stderr: " << r.err;
  return ::testing::AssertionSuccess();
}

// Starts `command` in dir with stderr to err.txt, waits until stderr shows progress
// ("10" of 0...10...20) or max 30 s, sends `signal`, and waits for the process.
Interrupted interrupt_when_running(const std::string& dir, const std::string& command, const std::string& signal) {
  const std::string script =
      // `cd` first: `cd D && cmd &` would background a subshell and $! would not be heatcover.
      "cd " + shell_quote(dir) + " || exit 9; ts=$(date +%s%N); " + command + " 2>err.txt & p=$!; "
      "for i in $(seq 1 3000); do grep -q '10' err.txt 2>/dev/null && break; sleep 0.05; done; "
      "t0=$(date +%s%N); kill -" + signal + " $p; wait $p; rc=$?; t1=$(date +%s%N); "
      "echo $rc $(( (t0 - ts) / 1000000 )) $(( (t1 - t0) / 1000000 ))";
  const RunResult r = run_shell(script);
  Interrupted out;
  std::istringstream in(r.out);
  long before_ms = -1, ms = -1;
  in >> out.exit_code >> before_ms >> ms;
  out.before_s = before_ms / 1000.0;
  out.latency_s = ms / 1000.0;
  std::fprintf(stderr, "signal latency: %.3f s after %.3f s of work\n", out.latency_s, out.before_s);
  out.err = read_file(dir + "/err.txt");
  return out;
}

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> t;
  for (const auto& name : list_dir(dir))
    if (name.find(".tmp-") != std::string::npos) t.push_back(name);
  return t;
}

// A 2000 x 2000 heat raster: planning 50 UAVs over it takes several seconds.
class Signals : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    shared_ = temp_dir("signals");
    std::vector<float> h(2000u * 2000u);
    for (size_t i = 0; i < h.size(); ++i) h[i] = 0.2f + 0.2f * float((i * 2654435761u >> 7) % 5);
    make_heat(shared_ + "/big-heat.tif", 2000, 2000, h, {700000, 40, 0, 2100000, 0, -40});
    // A 10 x 10 mosaic of the sample (5150 x 4030 px) through a VRT: tiling it takes seconds.
    std::string vrt = "<VRTDataset rasterXSize=\"5150\" rasterYSize=\"4030\">\n"
                      "<SRS>EPSG:32618</SRS><GeoTransform>792988, 5, 0, 2050382, 0, -5</GeoTransform>\n";
    for (int b = 1; b <= 4; ++b) {
      vrt += "<VRTRasterBand dataType=\"Byte\" band=\"" + std::to_string(b) + "\">\n";
      for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
          vrt += "<SimpleSource><SourceFilename>" + sample_image() + "</SourceFilename><SourceBand>" +
                 std::to_string(b) + "</SourceBand><SrcRect xOff=\"0\" yOff=\"0\" xSize=\"515\" ySize=\"403\"/>"
                 "<DstRect xOff=\"" + std::to_string(j * 515) + "\" yOff=\"" + std::to_string(i * 403) +
                 "\" xSize=\"515\" ySize=\"403\"/></SimpleSource>\n";
      vrt += "</VRTRasterBand>\n";
    }
    write_text(shared_ + "/mosaic.vrt", vrt + "</VRTDataset>\n");
  }
  static inline std::string shared_;
};

// The paper planners abort on a signal. The optimiser `best` is anytime by design: a signal
// during its search ends the search and the best plan so far is written (exit 0); that
// behaviour is tested in tests/plan/BestTest.cpp.
TEST_P(Signals, PlanStopsCleanlyAndKeepsPreviousOutput) {
  const std::string dir = temp_dir("signal-plan");
  write_text(dir + "/routes.geojson", "{\"previous\":true}\n");
  const auto r = interrupt_when_running(
      dir, shell_quote(HEATCOVER_BIN) + " plan " + shell_quote(shared_ + "/big-heat.tif") +
               " -o routes.geojson --overwrite --progress --uavs 50 --endurance 200km --algorithm svrec",
      GetParam());
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(stopped_promptly(r));
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir + "/routes.geojson"), "{\"previous\":true}\n");
  EXPECT_TRUE(temporaries(dir).empty());
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"err.txt", "routes.geojson"}));
}

TEST_P(Signals, TileStopsCleanlyAndKeepsPreviousOutput) {
  const std::string dir = temp_dir("signal-tile");
  write_text(dir + "/cells.gpkg", "previous cells\n");
  const auto r = interrupt_when_running(
      dir, shell_quote(HEATCOVER_BIN) + " tile " + shell_quote(shared_ + "/mosaic.vrt") +
               " -o cells.gpkg --overwrite --progress",
      GetParam());
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(stopped_promptly(r));
  EXPECT_EQ(read_file(dir + "/cells.gpkg"), "previous cells\n");
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"cells.gpkg", "err.txt"}));
}

// A grid of 6.25 million cells (a sparse 20000 x 20000 px GeoTIFF of 5 m pixels): stopped at
// 10%, 600 000 cells are already in the GeoPackage. GDAL used to build their R-tree while
// closing the abandoned file (70 s for 25 million cells); the index is now built only on
// success. SIGINT only: SIGTERM takes the same path (TileStopsCleanly...).
TEST(SignalsOnHugeGrids, TileOfMillionsOfCellsStopsAtOnce) {
  const std::string dir = temp_dir("signal-tile-huge");
  RasterSpec s;
  s.width = s.height = 20000;
  s.fill = 0;
  s.options = {"SPARSE_OK=TRUE", "TILED=YES", "BLOCKXSIZE=1024", "BLOCKYSIZE=1024"};
  make_raster(dir + "/huge.tif", s);
  const auto r = interrupt_when_running(dir, shell_quote(HEATCOVER_BIN) + " tile huge.tif -o cells.gpkg --progress",
                                        "INT");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(stopped_promptly(r));
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"err.txt", "huge.tif"}));
}

TEST_P(Signals, PlanToStdoutLeavesNoTemporaryInTmpdir) {
  const std::string dir = temp_dir("signal-stdout");
  fs::create_directories(dir + "/tmp");
  const auto r = interrupt_when_running(
      dir, "TMPDIR=" + shell_quote(dir + "/tmp") + " " + shell_quote(HEATCOVER_BIN) + " plan " +
               shell_quote(shared_ + "/big-heat.tif") + " -o - --progress --uavs 50 --endurance 200km --algorithm svrec >out.json",
      GetParam());
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(list_dir(dir + "/tmp").empty());
  EXPECT_EQ(fs::file_size(dir + "/out.json"), 0u);
}

INSTANTIATE_TEST_SUITE_P(Sig, Signals, ::testing::Values("INT", "TERM"));

// The sample's model comes from the fixture (support/HaitiFixture.hpp): the loop does not
// train it again.
TEST(KillLoop, RecordSurvivesTenSigkills) {
  const RunResult r = run_shell("HEATCOVER=" + shell_quote(HEATCOVER_BIN) + " KILL_LOOP_MODEL=" +
                                shell_quote(haiti().model) + " " +
                                shell_quote(std::string(HEATCOVER_SOURCE_DIR) + "/scripts/kill-loop") + " 10");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("record valid every time"), std::string::npos) << r.err << r.out;
}

}  // namespace
