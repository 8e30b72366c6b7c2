#include "geo/RasterInfoJson.hpp"

#include <cpl_json.h>
#include <gtest/gtest.h>

#include "support/SyntheticRaster.hpp"

using namespace heatcover;
using namespace heatcover::geo;

TEST(RasterInfoJson, ReportsGridAndBandRoles) {
  test::SyntheticRaster r;
  r.path = "/vsimem/info_json_rgba.tif";
  r.width = 100;
  r.height = 50;
  r.bands = 4;
  r.creation_options = {"PHOTOMETRIC=RGB", "ALPHA=YES"};
  r.gt = {500000, 4, 0, 4000000, 0, -4};
  const RasterInfo info = describe_raster(test::write_raster(r), {});
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(raster_info_json(info)));
  const CPLJSONObject root = doc.GetRoot();
  EXPECT_EQ(root.GetInteger("size/width"), 100);
  EXPECT_EQ(root.GetInteger("band_count"), 4);
  EXPECT_EQ(root.GetString("data_type"), "Byte");
  EXPECT_EQ(root.GetInteger("band_roles/red"), 1);
  EXPECT_EQ(root.GetInteger("band_roles/blue"), 3);
  EXPECT_EQ(root.GetInteger("band_roles/alpha"), 4);
  EXPECT_EQ(root.GetObj("band_roles/nir").GetType(), CPLJSONObject::Type::Null);
  EXPECT_EQ(root.GetArray("bands")[3].GetString("role"), "alpha");
  EXPECT_EQ(root.GetString("grid/crs/id"), "EPSG:32633");
  EXPECT_EQ(root.GetInteger("grid/rows"), 5);
  EXPECT_EQ(root.GetInteger("grid/cols"), 10);
  EXPECT_EQ(root.GetLong("grid/cells"), 50);
  EXPECT_DOUBLE_EQ(root.GetDouble("grid/cell_size_m"), 40.0);
  EXPECT_FALSE(root.GetBool("grid/reprojected", true));
  EXPECT_TRUE(root.GetBool("crs/projected_in_ground_metres"));
  EXPECT_NEAR(root.GetDouble("pixel_size_m/x"), 4.0016, 1e-3);
}
