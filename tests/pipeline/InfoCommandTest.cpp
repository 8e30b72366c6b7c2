// `heatcover info` as a process on the real scenes.
#include <cpl_json.h>
#include <gtest/gtest.h>

#include "support/TestSupport.hpp"

using namespace heatcover::test;

namespace {
std::string scene(const std::string& rel) { return std::string(HEATCOVER_TEST_DATA) + "/imagery/" + rel; }
CPLJSONObject info(const std::string& rel, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"info", scene(rel)};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = run_heatcover(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.LoadMemory(r.out)) << r.out;
  return doc.GetRoot();
}
}  // namespace

TEST(InfoCommand, HaitiKeepsItsUtmZoneAndReadsBandFourAsNir) {
  const CPLJSONObject j = info("haiti_rgbn_geowombat/rgbn.tif");
  EXPECT_EQ(j.GetInteger("size/width"), 515);
  EXPECT_EQ(j.GetInteger("size/height"), 403);
  EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:32618");
  EXPECT_FALSE(j.GetBool("grid/reprojected", true));
  EXPECT_EQ(j.GetInteger("grid/rows"), 51);  // 2015 m
  EXPECT_EQ(j.GetInteger("grid/cols"), 65);  // 2575 m
  EXPECT_DOUBLE_EQ(j.GetDouble("grid/origin_x"), 792988);
  EXPECT_DOUBLE_EQ(j.GetDouble("grid/origin_y"), 2050382);
  EXPECT_EQ(j.GetInteger("band_roles/nir"), 4);
  EXPECT_EQ(j.GetInteger("grid/pixels_per_cell"), 8);
  EXPECT_NEAR(j.GetDouble("pixel_size_m/x"), 5.0, 0.01);
}

TEST(InfoCommand, SwellendamDegreesGoToUtm34S) {
  const CPLJSONObject j = info("swellendam_aerial_qgis/3420B_2010_328_RGB_LATLNG.tif");
  EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:32734");
  EXPECT_TRUE(j.GetBool("grid/reprojected"));
  EXPECT_FALSE(j.GetBool("crs/projected_in_ground_metres", true));
  EXPECT_EQ(j.GetInteger("band_roles/alpha"), 4);
  EXPECT_NE(j.GetString("validity").find("alpha"), std::string::npos);
  EXPECT_NEAR(j.GetDouble("pixel_size_m/x"), 2.31, 0.02);
  EXPECT_NEAR(j.GetDouble("pixel_size_m/y"), 2.77, 0.02);
}

TEST(InfoCommand, ManilaWorldMercatorGoesToUtm51N) {
  const CPLJSONObject j = info("manila_oam_deepforest/5b90f92da0d7280005fab355_4310.tif");
  EXPECT_EQ(j.GetString("crs/name"), "WGS 84 / World Mercator");
  EXPECT_NEAR(j.GetDouble("crs/scale_error"), 0.033, 0.002);
  EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:32651");
  EXPECT_NE(j.GetString("grid/crs/reason").find("scale error"), std::string::npos);
}

TEST(InfoCommand, NaipUntaggedAndAtlantaSixteenBitGray) {
  CPLJSONObject j = info("naip_north_dakota_opengeos/m_4709963_se_14_1_20200831.tif");
  EXPECT_EQ(j.GetInteger("band_roles/red"), 1);
  EXPECT_EQ(j.GetInteger("band_roles/nir"), 4);
  EXPECT_NE(j.GetString("band_roles/reason").find("untagged"), std::string::npos);
  EXPECT_DOUBLE_EQ(j.GetDouble("nodata"), 0);
  j = info("atlanta_spacenet_solaris/sample_geotiff.tif");
  EXPECT_EQ(j.GetString("data_type"), "UInt16");
  EXPECT_EQ(j.GetInteger("band_roles/gray"), 1);
  EXPECT_EQ(j.GetInteger("grid/rows"), 12);  // 450 m
}

TEST(InfoCommand, CellSizeAndTargetSrs) {
  CPLJSONObject j = info("netherlands_aerial_deepforest/test_tiled.tif", {"--cell-size", "50m"});
  EXPECT_EQ(j.GetInteger("grid/rows"), 5);  // 250 m
  EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:28992");
  j = info("netherlands_aerial_deepforest/test_tiled.tif", {"-t_srs", "EPSG:32631"});
  EXPECT_EQ(j.GetString("grid/crs/id"), "EPSG:32631");
  EXPECT_TRUE(j.GetBool("grid/reprojected"));
}

TEST(InfoCommand, ErrorsAndHelp) {
  RunResult r = run_heatcover({"info", "/no/such/image.tif"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "ERROR: info: /no/such/image.tif: no such file\n");
  EXPECT_TRUE(r.out.empty());
  r = run_heatcover({"info"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_heatcover({"info", scene("haiti_rgbn_geowombat/rgbn.tif"), "--cell-size", "0"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_heatcover({"info", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Usage: heatcover info"), std::string::npos);
}
