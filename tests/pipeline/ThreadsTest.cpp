// --threads on tile, classify and run: the outputs are byte-identical for any number of
// threads (GPKG compared through ogrinfo, its bytes carry a timestamp), the default follows
// GDAL_NUM_THREADS, bad values are usage errors, Ctrl-C with workers leaves nothing.
// Library level: tile_image and compute_cell_features on /vsimem/ rasters (direct and
// warped reads) and on the Haiti sample; CLI level: the real binary on the sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "classify/Classify.hpp"
#include "support/SyntheticRaster.hpp"
#include "geo/Tiler.hpp"
#include "robustness/RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::test;

namespace {

// A textured 3-band raster with a no-data corner: 330 x 290 px of 1 m -> 9 x 8 cells of 40 m.
SyntheticRaster textured(const std::string& path, const std::string& srs, std::array<double, 6> gt) {
  SyntheticRaster r;
  r.path = path;
  r.width = 330;
  r.height = 290;
  r.bands = 3;
  r.gt = gt;
  r.srs = srs;
  r.has_nodata = true;
  r.nodata = 0;
  r.value = [](int b, int x, int y) {
    if (x + y < 60) return 0.0;  // no-data corner
    const unsigned h = unsigned(x * 73856093) ^ unsigned(y * 19349663) ^ unsigned(b * 83492791);
    return double(1 + (h >> 5) % 200 + (x / 37 + y / 23) % 50);
  };
  return r;
}

std::string tile_to_geojson(const std::string& image, const std::string& out, int threads) {
  geo::TileOptions o;
  o.image = image;
  o.output = out;
  o.overwrite = true;
  o.threads = threads;
  const geo::TileResult r = geo::tile_image(o);
  EXPECT_GT(r.cells_with_data, 0);
  return read_file(out);
}

std::string cmd_output(const std::string& command) {
  const RunResult r = run_shell(command);
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  return r.out;
}

// Every feature of a vector file as ogrinfo lists them (no file name in the text), without
// the update_time of the QGIS style stored with the cells.
std::string ogr_dump(const std::string& path) {
  std::istringstream in(cmd_output("ogrinfo -ro -al -q " + shell_quote(path)));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("update_time") == std::string::npos) out += line + "\n";
  EXPECT_NE(out.find("OGRFeature"), std::string::npos) << out.substr(0, 400);
  return out;
}

// a == b, and where they first differ when not (gtest's diff of long texts is quadratic).
::testing::AssertionResult same_text(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const size_t from = i > 80 ? i - 80 : 0;
  return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size() << ", first difference at byte "
                                       << i << ":\n" << a.substr(from, 200) << "\n----\n" << b.substr(from, 200);
}

// The report without its timings.
std::string report_without_times(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("_s\":") == std::string::npos) out += line + "\n";
  return out;
}

RunResult heatcover_env(const std::string& env, const std::vector<std::string>& args) {
  std::string cmd = env + " " + shell_quote(HEATCOVER_BIN);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  return run_shell(cmd + " </dev/null");
}

}  // namespace

// --- library -----------------------------------------------------------------------------

TEST(TileThreads, DirectReadsAreIdenticalForAnyThreadCount) {
  const std::string dir = temp_dir("threads-tile-direct");
  const std::string img = write_raster(textured("/vsimem/threads-direct.tif", "EPSG:32618",
                                                {792988, 1, 0, 2050382, 0, -1}));
  const std::string one = tile_to_geojson(img, dir + "/t1.geojson", 1);
  EXPECT_NE(one.find("b3_std"), std::string::npos);
  for (int t : {2, 3, 8, 50})
    EXPECT_TRUE(same_text(tile_to_geojson(img, dir + "/t" + std::to_string(t) + ".geojson", t), one)) << t << " threads";
  remove_raster(img);
}

TEST(TileThreads, WarpedReadsAreIdenticalForAnyThreadCount) {
  // Geographic coordinates: the reader goes through GDAL's warper onto a UTM grid.
  const std::string dir = temp_dir("threads-tile-warped");
  const std::string img = write_raster(textured("/vsimem/threads-warped.tif", "EPSG:4326",
                                                {-72.3, 0.00001, 0, 18.55, 0, -0.00001}));
  const std::string one = tile_to_geojson(img, dir + "/t1.geojson", 1);
  for (int t : {2, 3})
    EXPECT_TRUE(same_text(tile_to_geojson(img, dir + "/t" + std::to_string(t) + ".geojson", t), one)) << t << " threads";
  remove_raster(img);
}

TEST(ClassifyThreads, CellFeaturesAreIdenticalForAnyThreadCount) {
  const std::string image = sample_image();
  geo::GridOptions g;
  const geo::CellGrid grid = geo::describe_raster(image, g).grid;
  classify::FeatureOptions fo;
  const auto one = classify::compute_cell_features(image, grid, fo, 0.5, "", 224, no_progress(),
                                                   std::nullopt, 1);
  ASSERT_EQ(one.features.rows, grid.rows * grid.cols);
  ASSERT_TRUE(one.features.isContinuous());
  for (int t : {2, 3, 7}) {
    const auto many = classify::compute_cell_features(image, grid, fo, 0.5, "", 224, no_progress(),
                                                      std::nullopt, t);
    ASSERT_EQ(many.features.size(), one.features.size());
    ASSERT_TRUE(many.features.isContinuous());
    EXPECT_EQ(std::memcmp(many.features.data, one.features.data, one.features.total() * one.features.elemSize()), 0)
        << t << " threads";
    EXPECT_EQ(many.valid_fraction, one.valid_fraction);
    EXPECT_EQ(many.usable, one.usable);
  }
  // Without window features (no rows above and below kept) too.
  fo.window = false;
  const auto a = classify::compute_cell_features(image, grid, fo, 0.5, "", 224, no_progress(), std::nullopt, 1);
  const auto b = classify::compute_cell_features(image, grid, fo, 0.5, "", 224, no_progress(), std::nullopt, 3);
  ASSERT_EQ(a.features.size(), b.features.size());
  EXPECT_EQ(cv::norm(a.features, b.features, cv::NORM_INF), 0.0);
}

// --- command line ------------------------------------------------------------------------

TEST(TileThreadsCli, GeoJsonFor1To3ThreadsAndGpkgFor1And3AreIdentical) {
  const std::string dir = temp_dir("threads-tile-cli");
  std::string geojson1, gpkg1;
  for (int t : {1, 2, 3}) {
    const std::string n = std::to_string(t);
    ASSERT_TRUE(succeeds({"tile", sample_image(), "-o", dir + "/c" + n + ".geojson", "--threads", n, "-q"}));
    const std::string geojson = read_file(dir + "/c" + n + ".geojson");
    if (t == 2) {
      EXPECT_TRUE(same_text(geojson, geojson1));
      continue;
    }
    ASSERT_TRUE(succeeds({"tile", sample_image(), "-o", dir + "/c" + n + ".gpkg", "--threads", n, "-q"}));
    const std::string gpkg = ogr_dump(dir + "/c" + n + ".gpkg");
    if (t == 1) {
      geojson1 = geojson;
      gpkg1 = gpkg;
      EXPECT_NE(geojson1.find("b4_mean"), std::string::npos);
      continue;
    }
    EXPECT_TRUE(same_text(geojson, geojson1)) << t << " threads";
    EXPECT_TRUE(same_text(gpkg, gpkg1)) << t << " threads";
  }
}

TEST(TileThreadsCli, StdinWithThreadsIsTheFileWithOne) {
  const std::string dir = temp_dir("threads-tile-stdin");
  const RunResult file = run_shell(shell_quote(HEATCOVER_BIN) + " tile " + shell_quote(sample_image()) +
                                   " -o - --threads 1 -q");
  ASSERT_EQ(file.exit_code, 0) << file.err;
  const RunResult r = run_shell(shell_quote(HEATCOVER_BIN) + " tile - -o - --threads 3 -q < " + shell_quote(sample_image()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(r.out.size(), 1000u);
  EXPECT_TRUE(same_text(r.out, file.out));
  EXPECT_TRUE(list_dir(dir).empty());
}

TEST(ClassifyThreadsCli, PredictionIsIdenticalFor1And3Threads) {
  const HaitiFixture& h = haiti();
  const std::string dir = temp_dir("threads-classify-model");
  auto outputs = [&](const std::string& n) {
    return std::vector<std::string>{"classify", h.image, "--model", h.model, "-o", dir + "/heat" + n + ".tif",
                                    "--probabilities", dir + "/p" + n + ".tif", "--classes-out",
                                    dir + "/classes" + n + ".geojson", "--threads", n};
  };
  std::vector<std::string> one = outputs("1");
  one.push_back("-q");
  ASSERT_TRUE(succeeds(one));
  // 3 threads, with -v: it names the threads of the feature pass (not GDAL_NUM_THREADS's 2).
  std::vector<std::string> three = outputs("3");
  three.push_back("-v");
  const RunResult v = heatcover_env("GDAL_NUM_THREADS=2", three);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.err.find("classify: 3 threads for the cell features"), std::string::npos) << v.err;
  EXPECT_TRUE(same_text(read_file(dir + "/heat3.tif"), read_file(dir + "/heat1.tif")));
  EXPECT_TRUE(same_text(read_file(dir + "/p3.tif"), read_file(dir + "/p1.tif")));
  EXPECT_TRUE(same_text(read_file(dir + "/classes3.geojson"), read_file(dir + "/classes1.geojson")));
}

TEST(ClassifyThreadsCli, TrainingOnOneThreadGivesTheFixturesOutputs) {
  // The fixture trained with the default (ALL_CPUS); the same run on one thread must give
  // the same bytes: model, heat, probabilities, classes, report (timings aside).
  const HaitiFixture& h = haiti();
  const std::string dir = temp_dir("threads-classify-train");
  std::vector<std::string> args = {"classify", h.image, "--labels", h.labels, "--threads", "1", "-q"};
  for (const auto& a : haiti_classify_outputs(dir)) args.push_back(a);
  ASSERT_TRUE(succeeds(args));
  for (const char* f : {"/heat.tif", "/probabilities.tif", "/classes.geojson", "/model.yml"})
    EXPECT_TRUE(same_text(read_file(dir + f), read_file(h.dir + f))) << f;
  EXPECT_TRUE(same_text(report_without_times(dir + "/report.json"), report_without_times(h.report)));
  EXPECT_TRUE(same_text(ogr_dump(dir + "/todo.gpkg"), ogr_dump(h.todo)));
}

TEST(ThreadsCli, BadValuesAreUsageErrorsWithoutTrace) {
  const std::string dir = temp_dir("threads-bad");
  for (const char* bad : {"0", "-3", "abc", "1.5", ""})
    EXPECT_TRUE(refused_without_trace(dir, {"tile", sample_image(), "-o", dir + "/c.gpkg", "--threads", bad}, 2,
                                      {"tile", "threads"}))
        << bad;
  for (const char* bad : {"0", "abc"}) {
    EXPECT_TRUE(refused_without_trace(dir, {"classify", sample_image(), "--labels", sample_labels(), "-o",
                                            dir + "/h.tif", "--threads", bad},
                                      2, {"classify", "threads"}))
        << bad;
    EXPECT_TRUE(refused_without_trace(dir, {"run", sample_image(), "--labels", sample_labels(), "-o",
                                            dir + "/run", "--endurance", "5km", "--threads", bad},
                                      2, {"run", "threads"}))
        << bad;
  }
  // A bad GDAL_NUM_THREADS is refused when --threads is left to follow it.
  const RunResult r = heatcover_env("GDAL_NUM_THREADS=lots", {"tile", sample_image(), "-o", dir + "/c.gpkg"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("GDAL_NUM_THREADS 'lots'"), std::string::npos) << r.err;
  EXPECT_TRUE(list_dir(dir).empty());
}

TEST(ThreadsCli, DefaultFollowsGdalNumThreads) {
  const std::string dir = temp_dir("threads-default");
  const std::string out = dir + "/c.geojson";
  RasterSpec spec;  // 100 x 100 px of 5 m: 13 x 13 cells, tiled in a moment
  const std::string image = dir + "/small.tif";
  make_raster(image, spec);
  auto threads_line = [&](const std::string& env, std::vector<std::string> extra) {
    std::vector<std::string> args = {"tile", image, "-o", out, "--overwrite", "-v"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = heatcover_env(env, args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(r.err);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("tile: ", 0) == 0 && line.find(" thread") != std::string::npos) return line;
    return std::string("(no threads line in: " + r.err + ")");
  };
  EXPECT_EQ(threads_line("GDAL_NUM_THREADS=1", {}), "tile: 1 thread");
  EXPECT_EQ(threads_line("GDAL_NUM_THREADS=3", {}), "tile: 3 threads");
  EXPECT_EQ(threads_line("GDAL_NUM_THREADS=1", {"--config", "GDAL_NUM_THREADS", "2"}), "tile: 2 threads");
  EXPECT_EQ(threads_line("GDAL_NUM_THREADS=1", {"--threads", "3"}), "tile: 3 threads");
  const int n = std::stoi(cmd_output("nproc"));
  const std::string all = "tile: " + std::to_string(n) + (n == 1 ? " thread" : " threads");
  EXPECT_EQ(threads_line("env -u GDAL_NUM_THREADS", {}), all);
  EXPECT_EQ(threads_line("GDAL_NUM_THREADS=ALL_CPUS", {}), all);
  // Without -v the line is not printed.
  const RunResult quiet = heatcover_env("GDAL_NUM_THREADS=3", {"tile", image, "-o", out, "--overwrite"});
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("3 threads"), std::string::npos) << quiet.err;
}

namespace {

// An n x n mosaic of the sample (n x 515 x n x 403 px) through a VRT: at n = 10 tiling it
// takes seconds, at n = 5 classifying it does.
std::string mosaic(const std::string& dir, int n) {
  std::string vrt = "<VRTDataset rasterXSize=\"" + std::to_string(515 * n) + "\" rasterYSize=\"" +
                    std::to_string(403 * n) + "\">\n"
                    "<SRS>EPSG:32618</SRS><GeoTransform>792988, 5, 0, 2050382, 0, -5</GeoTransform>\n";
  for (int b = 1; b <= 4; ++b) {
    vrt += "<VRTRasterBand dataType=\"Byte\" band=\"" + std::to_string(b) + "\">\n";
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        vrt += "<SimpleSource><SourceFilename>" + sample_image() + "</SourceFilename><SourceBand>" +
               std::to_string(b) + "</SourceBand><SrcRect xOff=\"0\" yOff=\"0\" xSize=\"515\" ySize=\"403\"/>"
               "<DstRect xOff=\"" + std::to_string(j * 515) + "\" yOff=\"" + std::to_string(i * 403) +
               "\" xSize=\"515\" ySize=\"403\"/></SimpleSource>\n";
    vrt += "</VRTRasterBand>\n";
  }
  const std::string path = dir + "/mosaic" + std::to_string(n) + ".vrt";
  write_text(path, vrt + "</VRTDataset>\n");
  return path;
}

// Starts `command` in dir, waits for "10" in its progress (max 30 s), sends SIGINT, waits.
int interrupt_at_10_percent(const std::string& dir, const std::string& command) {
  const RunResult r = run_shell(
      "cd " + shell_quote(dir) + " || exit 9; " + command + " 2>err.txt & p=$!; "
      "for i in $(seq 1 600); do grep -q '10' err.txt 2>/dev/null && break; sleep 0.05; done; "
      "kill -INT $p; wait $p; echo $?");
  return std::atoi(r.out.c_str());
}

}  // namespace

TEST(ThreadsCli, CtrlCWithWorkersLeavesNothing) {
  const std::string shared = temp_dir("threads-signal-input");
  const std::string vrt = mosaic(shared, 10), small = mosaic(shared, 5);
  {
    const std::string dir = temp_dir("threads-signal-tile");
    write_text(dir + "/cells.gpkg", "previous cells\n");
    const int rc = interrupt_at_10_percent(
        dir, shell_quote(HEATCOVER_BIN) + " tile " + shell_quote(vrt) + " -o cells.gpkg --overwrite --progress --threads 3");
    EXPECT_EQ(rc, 130) << read_file(dir + "/err.txt");
    EXPECT_NE(read_file(dir + "/err.txt").find("interrupted"), std::string::npos);
    EXPECT_EQ(read_file(dir + "/cells.gpkg"), "previous cells\n");
    EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"cells.gpkg", "err.txt"}));
  }
  {
    const std::string dir = temp_dir("threads-signal-classify");
    const int rc = interrupt_at_10_percent(
        dir, shell_quote(HEATCOVER_BIN) + " classify " + shell_quote(small) + " --model " + shell_quote(haiti().model) +
                 " -o heat.tif --classes-out classes.gpkg --progress --threads 2");
    EXPECT_EQ(rc, 130) << read_file(dir + "/err.txt");
    EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"err.txt"}));
  }
}
