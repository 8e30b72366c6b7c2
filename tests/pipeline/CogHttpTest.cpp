// Cloud-Optimized GeoTIFFs over HTTP: info, tile, classify and run read /vsicurl/ URLs
// served by tests/geo/range_server.py on 127.0.0.1 (Range requests, bytes counted), and
// read only the windows and the overview level they need (docs/large-imagery.md, "Cloud-Optimized GeoTIFFs over HTTP").
#include <gtest/gtest.h>
#include <signal.h>

#include <cpl_json.h>
#include <gdal_priv.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover::test;

namespace {

std::string g_dir, g_base;
long long g_pid = 0;
long long g_atlanta_bytes = 0;

std::string imagery(const std::string& rel) { return std::string(HEATCOVER_TEST_DATA) + "/imagery/" + rel; }

long long http_counter(const std::string& what) {
  const RunResult r = run_shell("curl -s --noproxy '*' " + g_base + "/" + what);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return std::atoll(r.out.c_str());
}
void reset_bytes() { http_counter("__reset__"); }
long long bytes_served() { return http_counter("__bytes__"); }

class CogHttp : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g_dir = temp_dir("cog-http");
    // A COG of the Atlanta scene (900 x 900 px of 0.5 m, 1 band UInt16) with 128 px tiles,
    // so it has overviews of 450, 225 and 112 px; and one of the Haiti sample (5 m, 4 bands).
    for (const auto& [src, dst] : {std::pair<std::string, std::string>{imagery("atlanta_spacenet_solaris/sample_geotiff.tif"), "atlanta.tif"},
                                   {std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif", "haiti.tif"}}) {
      const RunResult r = run_shell("gdal_translate -q -of COG -co BLOCKSIZE=128 -co COMPRESS=DEFLATE " +
                                    shell_quote(src) + " " + shell_quote(g_dir + "/" + dst));
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    g_atlanta_bytes = std::atoll(run_shell("stat -c %s " + shell_quote(g_dir + "/atlanta.tif")).out.c_str());
    // The server binds port 0 and writes the port the OS gave it; `timeout` ends it should
    // this program die before TearDownTestSuite.
    const std::string port_file = g_dir + "/port";
    const RunResult r = run_shell("timeout 900 python3 " + shell_quote(std::string(HEATCOVER_SOURCE_DIR) + "/tests/geo/range_server.py") +
                                  " " + shell_quote(g_dir) + " " + shell_quote(port_file) + " >/dev/null 2>&1 & echo $!");
    ASSERT_EQ(r.exit_code, 0);
    g_pid = std::atoll(r.out.c_str());
    for (int i = 0; i < 600 && !file_exists(port_file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(file_exists(port_file)) << "range_server.py did not start";
    g_base = "http://127.0.0.1:" + read_file(port_file);
    // GDAL's usual settings for COGs on object storage (docs/large-imagery.md): no directory listing,
    // only .tif URLs, no proxy for the local server.
    setenv("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR", 1);
    setenv("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".tif", 1);
    setenv("GDAL_HTTP_TIMEOUT", "60", 1);
    setenv("NO_PROXY", "127.0.0.1", 1);
    setenv("no_proxy", "127.0.0.1", 1);
  }
  static void TearDownTestSuite() {
    if (g_pid > 0) kill(pid_t(g_pid), SIGTERM);
  }
  static std::string url(const std::string& name) { return "/vsicurl/" + g_base + "/" + name; }
};

CPLJSONObject json_of(const std::string& text) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.LoadMemory(text)) << text;
  return doc.GetRoot();
}

int feature_count(const std::string& path) {
  const RunResult r = run_shell("ogrinfo -so -al " + shell_quote(path) + " | grep 'Feature Count'");
  return std::atoi(r.out.substr(r.out.find(':') + 1).c_str());
}

}  // namespace

TEST_F(CogHttp, InfoReadsTheHeaderOnly) {
  reset_bytes();
  const RunResult r = run_heatcover({"info", url("atlanta.tif")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long long bytes = bytes_served();
  std::printf("COG bytes: file %lld, info %lld\n", g_atlanta_bytes, bytes);
  const CPLJSONObject j = json_of(r.out);
  EXPECT_EQ(j.GetInteger("size/width"), 900);
  EXPECT_EQ(j.GetInteger("grid/overview/count"), 3);
  EXPECT_EQ(j.GetInteger("grid/overview/level"), -1);  // 80 px per cell side: full resolution
  // The documented bound: info reads at most 5% of the file (its header: one 16 KiB request).
  EXPECT_GT(bytes, 0);
  EXPECT_LE(bytes * 20, g_atlanta_bytes) << bytes << " of " << g_atlanta_bytes;
  // Plain http:// URLs are read through /vsicurl/ too.
  const RunResult plain = run_heatcover({"info", g_base + "/atlanta.tif"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(json_of(plain.out).GetInteger("size/height"), 900);
}

TEST_F(CogHttp, SmallSrcwinTileReadsASmallFraction) {
  const std::string out = g_dir + "/corner.gpkg";
  reset_bytes();
  const RunResult r = run_heatcover({"tile", url("atlanta.tif"), "--srcwin", "0", "0", "2", "2", "-q", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long long bytes = bytes_served();
  std::printf("COG bytes: file %lld, tile --srcwin 0 0 2 2 %lld\n", g_atlanta_bytes, bytes);
  EXPECT_EQ(feature_count(out), 4);
  // 2 x 2 cells = 160 x 160 of 900 x 900 px (3%), in 2 x 2 tiles of 128 px: at most 15% of the file.
  EXPECT_GT(bytes, 0);
  EXPECT_LE(bytes * 100, g_atlanta_bytes * 15) << bytes << " of " << g_atlanta_bytes;
}

TEST_F(CogHttp, OverviewLevelRunReadsLessThanFullResolution) {
  // --max-pixels-per-cell 10 on 80 px per 40 m cell: the 225 px overview (20 px per cell) is
  // the coarsest with at least 10 (the 112 px one has 9.96).
  const RunResult i = run_heatcover({"info", url("atlanta.tif"), "--max-pixels-per-cell", "10"});
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_EQ(json_of(i.out).GetInteger("grid/overview/level"), 1);
  EXPECT_DOUBLE_EQ(json_of(i.out).GetDouble("grid/overview/pixel_size"), 2.0);

  reset_bytes();
  const RunResult full = run_heatcover({"tile", url("atlanta.tif"), "-q", "-o", g_dir + "/full.gpkg"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const long long full_bytes = bytes_served();
  reset_bytes();
  const RunResult ovr = run_heatcover({"tile", url("atlanta.tif"), "--max-pixels-per-cell", "10", "-q", "-o", g_dir + "/ovr.gpkg"});
  ASSERT_EQ(ovr.exit_code, 0) << ovr.err;
  const long long ovr_bytes = bytes_served();
  EXPECT_EQ(feature_count(g_dir + "/full.gpkg"), 144);
  EXPECT_EQ(feature_count(g_dir + "/ovr.gpkg"), 144);
  // The full-resolution run reads the full-resolution tiles (not the overviews: at least 70%
  // of the file); the overview run 1/16 of their pixels.
  std::printf("COG bytes: file %lld, full-resolution tile %lld, --max-pixels-per-cell 10 tile %lld\n", g_atlanta_bytes,
              full_bytes, ovr_bytes);
  EXPECT_GE(full_bytes * 10, g_atlanta_bytes * 7) << full_bytes;
  EXPECT_LE(ovr_bytes * 4, full_bytes) << ovr_bytes << " vs " << full_bytes;
}

TEST_F(CogHttp, ClassifyAndRunReadAUrlAsTheLocalFile) {
  const HaitiFixture& h = haiti();
  const std::string local = g_dir + "/local.tif", remote = g_dir + "/remote.tif";
  const std::vector<std::string> win = {"--srcwin", "10", "5", "12", "12", "--model", h.model, "-q"};
  std::vector<std::string> a = {"classify", std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif", "-o", local};
  std::vector<std::string> b = {"classify", url("haiti.tif"), "-o", remote};
  a.insert(a.end(), win.begin(), win.end());
  b.insert(b.end(), win.begin(), win.end());
  const RunResult ra = run_heatcover(a);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  const RunResult rb = run_heatcover(b);
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  // Same pixels (the COG is lossless), same heat, class and confidence.
  const RunResult cmp = run_shell("gdalcompare.py " + shell_quote(local) + " " + shell_quote(remote) + " | tail -1");
  EXPECT_NE(cmp.out.find("Differences Found: 0"), std::string::npos) << cmp.out << cmp.err;

  const std::string dir = g_dir + "/run";
  const RunResult run = run_heatcover({"run", url("haiti.tif"), "--model", h.model, "--srcwin", "10", "5", "12", "12",
                                       "--start-cell", "3,3", "--endurance", "2km", "--algorithm", "zigzag", "-q", "-o", dir});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(file_exists(dir + "/heat.tif"));
  // The record names the URL, with its size and no SHA-256 (that would download all of it).
  const RunResult rec = run_shell("sqlite3 " + shell_quote(dir + "/mission.gpkg") +
                                  " \"SELECT path, size_bytes, coalesce(sha256,'') FROM input WHERE role = 'image'\"");
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  EXPECT_NE(rec.out.find(url("haiti.tif")), std::string::npos) << rec.out;
  EXPECT_EQ(rec.out.find("|-1|"), std::string::npos) << rec.out;
}

TEST_F(CogHttp, UnreachableUrlIsOneLineNamingIt) {
  const std::string out = g_dir + "/nothing.gpkg";
  for (const std::string& u : {url("missing.tif"), std::string("/vsicurl/http://127.0.0.1:1/closed.tif")}) {
    const RunResult r = run_heatcover({"tile", u, "-o", out});
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_EQ(r.err.find("ERROR: tile: " + u + ": "), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(out));
    const RunResult i = run_heatcover({"info", u});
    EXPECT_EQ(i.exit_code, 3) << i.err;
    EXPECT_TRUE(i.out.empty());
  }
}
