// Sharded runs on one global grid (docs/large-imagery.md, "Sharded runs"): its commands (GNU
// parallel over samples/shards/shard.sh, gdalbuildvrt, plan) on the Haiti sample give the
// one-shot heat raster cell for cell and the same plan; Slurm's array task and the lattice
// options place shards of different files on one grid.
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cpl_json.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover::test;

namespace {

const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kShards = std::string(HEATCOVER_SOURCE_DIR) + "/samples/shards";

// Exports HEATCOVER for the scripts (the binary under test, not one on the PATH).
std::string env() { return "HEATCOVER=" + shell_quote(HEATCOVER_BIN) + " "; }

CPLJSONObject info_json(const std::vector<std::string>& args) {
  std::vector<std::string> a = {"info"};
  a.insert(a.end(), args.begin(), args.end());
  const RunResult r = run_heatcover(a);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.LoadMemory(r.out)) << r.out;
  return doc.GetRoot();
}

// Every band of a and b equal cell for cell (same size and geotransform to 1e-6 m).
::testing::AssertionResult same_rasters(const std::string& a, const std::string& b) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> da(GDALDataset::Open(a.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  std::unique_ptr<GDALDataset> db(GDALDataset::Open(b.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!da || !db) return ::testing::AssertionFailure() << "cannot open " << a << " or " << b;
  const int w = da->GetRasterXSize(), h = da->GetRasterYSize();
  if (w != db->GetRasterXSize() || h != db->GetRasterYSize() || da->GetRasterCount() != db->GetRasterCount())
    return ::testing::AssertionFailure() << "sizes differ: " << w << "x" << h << "x" << da->GetRasterCount() << " vs "
                                         << db->GetRasterXSize() << "x" << db->GetRasterYSize() << "x"
                                         << db->GetRasterCount();
  double ga[6], gb[6];
  da->GetGeoTransform(ga);
  db->GetGeoTransform(gb);
  for (int i = 0; i < 6; ++i)
    if (std::fabs(ga[i] - gb[i]) > 1e-6) return ::testing::AssertionFailure() << "geotransforms differ at " << i;
  std::vector<float> va(size_t(w) * h), vb(size_t(w) * h);
  for (int band = 1; band <= da->GetRasterCount(); ++band) {
    if (da->GetRasterBand(band)->RasterIO(GF_Read, 0, 0, w, h, va.data(), w, h, GDT_Float32, 0, 0, nullptr) != CE_None ||
        db->GetRasterBand(band)->RasterIO(GF_Read, 0, 0, w, h, vb.data(), w, h, GDT_Float32, 0, 0, nullptr) != CE_None)
      return ::testing::AssertionFailure() << "cannot read band " << band;
    for (size_t i = 0; i < va.size(); ++i)
      if (va[i] != vb[i])
        return ::testing::AssertionFailure() << "band " << band << " differs at row " << i / size_t(w) << " col "
                                             << i % size_t(w) << ": " << va[i] << " vs " << vb[i];
  }
  return ::testing::AssertionSuccess();
}

// The plan's routes without the members that name the input file or the time.
std::string routes_of(const std::string& path) {
  const RunResult r = run_shell("ogrinfo -q -al -geom=SUMMARY " + shell_quote(path) + " | grep -v -i -E 'heat_path|heat|created|source'");
  return r.out;
}

}  // namespace

TEST(Shards, ParallelShardsMosaicEqualsOneShotAndPlansTheSame) {
  const HaitiFixture& h = haiti();
  const std::string dir = temp_dir("shards");
  // One shot (the model trained once; classify with --model on the whole scene).
  const RunResult one = run_heatcover({"classify", kImage, "--model", h.model, "-q", "-o", dir + "/heat.tif"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // docs/large-imagery.md, "Sharded runs": 51 x 65 cells in windows of 32 x 32 = 6 shards (the last column
  // of windows is 1 cell wide, the last row 19 cells high), 2 at a time.
  const RunResult count = run_shell(env() + shell_quote(kShards + "/shard.sh") + " count " + shell_quote(kImage) + " " +
                                    shell_quote(dir + "/sharded/shards") + " 32");
  ASSERT_EQ(count.exit_code, 0) << count.err;
  EXPECT_EQ(std::atoi(count.out.c_str()), 6);
  const RunResult par = run_shell(env() + "JOBS=2 " + shell_quote(kShards + "/parallel.sh") + " " + shell_quote(kImage) + " " +
                                  shell_quote(dir + "/sharded") + " 32 --model " + shell_quote(h.model) + " -q");
  ASSERT_EQ(par.exit_code, 0) << par.out << par.err;
  int tifs = 0;
  for (const auto& f : list_dir(dir + "/sharded/shards")) tifs += f.size() > 4 && f.compare(f.size() - 4, 4, ".tif") == 0;
  EXPECT_EQ(tifs, 6);
  EXPECT_TRUE(same_rasters(dir + "/heat.tif", dir + "/sharded/heat.vrt"));

  // plan reads the mosaic directly and gives the same plan.
  const std::vector<std::string> plan = {"--start-cell", "10,10", "--uavs", "2", "--endurance", "3km",
                                         "--iterations", "100", "-q"};
  std::vector<std::string> a = {"plan", dir + "/heat.tif", "-o", dir + "/one.geojson"};
  std::vector<std::string> b = {"plan", dir + "/sharded/heat.vrt", "-o", dir + "/sharded.geojson"};
  a.insert(a.end(), plan.begin(), plan.end());
  b.insert(b.end(), plan.begin(), plan.end());
  const RunResult pa = run_heatcover(a);
  ASSERT_EQ(pa.exit_code, 0) << pa.err;
  const RunResult pb = run_heatcover(b);
  ASSERT_EQ(pb.exit_code, 0) << pb.err;
  EXPECT_FALSE(routes_of(dir + "/one.geojson").empty());
  EXPECT_EQ(routes_of(dir + "/one.geojson"), routes_of(dir + "/sharded.geojson"));
  // The class names of the shards reach the exports through the mosaic.
  const RunResult kml = run_heatcover({"export", dir + "/sharded.geojson", "--heat", dir + "/sharded/heat.vrt", "-q",
                                       "-o", dir + "/sharded.kml"});
  ASSERT_EQ(kml.exit_code, 0) << kml.err;
  const RunResult kml1 = run_heatcover({"export", dir + "/one.geojson", "--heat", dir + "/heat.tif", "-q",
                                        "-o", dir + "/one.kml"});
  ASSERT_EQ(kml1.exit_code, 0) << kml1.err;
  EXPECT_EQ(read_file(dir + "/sharded.kml"), read_file(dir + "/one.kml"));

  // The Slurm array task k is shard k: the same file as GNU parallel's.
  const RunResult slurm = run_shell(env() + "SLURM_ARRAY_TASK_ID=4 HEATCOVER_SHARDS=" + shell_quote(kShards) + " " +
                                    shell_quote(kShards + "/slurm.sh") + " " + shell_quote(kImage) + " " +
                                    shell_quote(dir + "/slurm") + " 32 --model " + shell_quote(h.model) + " -q");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_TRUE(same_rasters(dir + "/sharded/shards/heat-00004.tif", dir + "/slurm/shards/heat-00004.tif"));
  // The Kubernetes Job runs the same script with its completion index.
  const std::string job = read_file(kShards + "/k8s-job.yaml");
  EXPECT_NE(job.find("completionMode: Indexed"), std::string::npos);
  EXPECT_NE(job.find("shard.sh \"$JOB_COMPLETION_INDEX\""), std::string::npos);
  EXPECT_NE(job.find("completions: 6"), std::string::npos);
}

TEST(Shards, WindowsCoverEveryCellOnce) {
  // --srcwin windows of the full grid (clipped at its edge) and the --projwin of the same
  // cells give the same sub-grid; their origins are whole cells from the full grid's.
  const CPLJSONObject full = info_json({kImage});
  const double ox = full.GetDouble("grid/origin_x"), oy = full.GetDouble("grid/origin_y");
  const CPLJSONObject win = info_json({kImage, "--srcwin", "60", "40", "32", "32"});
  EXPECT_EQ(win.GetInteger("grid/cols"), 5);   // 65 - 60
  EXPECT_EQ(win.GetInteger("grid/rows"), 11);  // 51 - 40
  EXPECT_DOUBLE_EQ(win.GetDouble("grid/origin_x"), ox + 60 * 40);
  EXPECT_DOUBLE_EQ(win.GetDouble("grid/origin_y"), oy - 40 * 40);
  EXPECT_EQ(win.GetInteger("grid/full/cols"), 65);
  EXPECT_EQ(win.GetInteger("grid/window/col_off"), 60);
  // The projwin of those cells' edges, and one whose edges are 1 m inside the border cells'
  // centres: the cells whose centre is inside.
  char pw[200];
  std::snprintf(pw, sizeof pw, "%.3f,%.3f,%.3f,%.3f", ox + 60 * 40, oy - 40 * 40, ox + 80 * 40, oy - 80 * 40);
  const CPLJSONObject p1 = info_json({kImage, std::string("--projwin=") + pw});
  EXPECT_EQ(p1.GetInteger("grid/cols"), 5);
  EXPECT_EQ(p1.GetInteger("grid/rows"), 11);
  EXPECT_EQ(p1.GetInteger("grid/window/row_off"), 40);
  std::snprintf(pw, sizeof pw, "%.3f %.3f %.3f %.3f", ox + 60 * 40 + 19, oy - 40 * 40 - 19, ox + 62 * 40 + 21,
                oy - 42 * 40 - 21);
  std::vector<std::string> args = {kImage, "--projwin"};
  for (const char* t = std::strtok(pw, " "); t; t = std::strtok(nullptr, " ")) args.emplace_back(t);
  const CPLJSONObject p2 = info_json(args);
  EXPECT_EQ(p2.GetInteger("grid/window/col_off"), 60);  // centre at +20 >= +19
  EXPECT_EQ(p2.GetInteger("grid/cols"), 3);             // centres +20, +60, +100 < +101
  EXPECT_EQ(p2.GetInteger("grid/rows"), 3);
}

TEST(Shards, FilesCutDifferentlyLandOnOneLattice) {
  const std::string dir = temp_dir("lattice");
  // Two overlapping parts of the scene, cut at pixels that are not cell edges.
  for (const auto& [name, win] : {std::pair<std::string, std::string>{"left.tif", "0 0 300 403"}, {"right.tif", "253 37 262 366"}}) {
    const RunResult r = run_shell("gdal_translate -q -srcwin " + win + " " + shell_quote(kImage) + " " + shell_quote(dir + "/" + name));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  auto on_lattice = [](double v, double origin) {
    const double k = (v - origin) / 40;
    return std::fabs(k - std::round(k)) < 1e-9;
  };
  // --grid-crs EPSG:32618 --grid-origin 100,200: both grids on that lattice.
  for (const char* f : {"left.tif", "right.tif"}) {
    const CPLJSONObject j = info_json({dir + "/" + f, "--grid-crs", "EPSG:32618", "--grid-origin", "100,200"});
    EXPECT_TRUE(on_lattice(j.GetDouble("grid/origin_x"), 100)) << f << " " << j.GetDouble("grid/origin_x");
    EXPECT_TRUE(on_lattice(j.GetDouble("grid/origin_y"), 200)) << f;
    EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:32618");
  }
  // --grid-crs alone: the lattice of 0,0 (multiples of the cell size).
  const CPLJSONObject z = info_json({dir + "/right.tif", "--grid-crs", "EPSG:32618"});
  EXPECT_TRUE(on_lattice(z.GetDouble("grid/origin_x"), 0));
  // --grid-from: the right part on the left part's grid (a raster with one pixel per cell of
  // it, as its heat raster would be).
  const CPLJSONObject l = info_json({dir + "/left.tif"});
  const double lx = l.GetDouble("grid/origin_x"), ly = l.GetDouble("grid/origin_y");
  const RunResult ref = run_shell("gdal_create -q -of GTiff -ot Byte -burn 1 -a_srs EPSG:32618 -outsize " +
                                  std::to_string(l.GetInteger("grid/cols")) + " " + std::to_string(l.GetInteger("grid/rows")) +
                                  " -a_ullr " + std::to_string(lx) + " " + std::to_string(ly) + " " +
                                  std::to_string(lx + 40 * l.GetInteger("grid/cols")) + " " +
                                  std::to_string(ly - 40 * l.GetInteger("grid/rows")) + " " + shell_quote(dir + "/left-grid.tif"));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const CPLJSONObject r = info_json({dir + "/right.tif", "--grid-from", dir + "/left-grid.tif"});
  EXPECT_TRUE(on_lattice(r.GetDouble("grid/origin_x"), lx)) << r.GetDouble("grid/origin_x") << " vs " << lx;
  EXPECT_TRUE(on_lattice(r.GetDouble("grid/origin_y"), ly)) << r.GetDouble("grid/origin_y") << " vs " << ly;
  EXPECT_NE(r.GetDouble("grid/origin_x"), lx);
}
