#include "classify/LandCover.hpp"

#include <gtest/gtest.h>

#include <memory>

#include <gdal_utils.h>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

constexpr double kX0 = 600000, kY0 = 4000000;

std::string wkt_of(int epsg) {
  OGRSpatialReference s;
  s.importFromEPSG(epsg);
  char* w = nullptr;
  s.exportToWkt(&w);
  std::string out = w;
  CPLFree(w);
  return out;
}

geo::CellGrid grid3x3() {
  geo::init_gdal();
  geo::CellGrid g;
  g.crs_wkt = wkt_of(32633);
  g.origin_x = kX0;
  g.origin_y = kY0;
  g.cell_size_m = 40;
  g.rows = 3;
  g.cols = 3;
  return g;
}

// 12 x 12 pixels of 10 m (4 x 4 per cell), WorldCover codes, no-data 0.
// fill(cell_row, cell_col, codes[16]) sets the 16 pixels of one cell in row-major order.
struct Synth {
  std::vector<uint8_t> px = std::vector<uint8_t>(144, 80);
  void fill(int r, int c, const std::vector<uint8_t>& codes) {
    for (int i = 0; i < 16; ++i) px[size_t((r * 4 + i / 4) * 12 + c * 4 + i % 4)] = codes[size_t(i)];
  }
  std::string write(const std::string& path) {
    geo::init_gdal();
    GDALDriver* d = GetGDALDriverManager()->GetDriverByName("GTiff");
    geo::DatasetPtr ds(d->Create(path.c_str(), 12, 12, 1, GDT_Byte, nullptr));
    double gt[6] = {kX0, 10, 0, kY0, 0, -10};
    ds->SetGeoTransform(gt);
    OGRSpatialReference s;
    s.importFromEPSG(32633);
    ds->SetSpatialRef(&s);
    ds->GetRasterBand(1)->SetNoDataValue(0);
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 12, 12, px.data(), 12, 12, GDT_Byte, 0, 0, nullptr),
              CE_None);
    return path;
  }
};

std::vector<uint8_t> mix(std::initializer_list<std::pair<int, uint8_t>> parts) {
  std::vector<uint8_t> v;
  for (const auto& [n, code] : parts) v.insert(v.end(), size_t(n), code);
  return v;
}

std::string synthetic(const std::string& name) {
  Synth s;
  s.fill(0, 0, mix({{16, 50}}));
  s.fill(0, 1, mix({{10, 10}, {6, 80}}));
  s.fill(0, 2, mix({{9, 30}, {7, 50}}));
  s.fill(1, 0, mix({{16, 0}}));
  s.fill(1, 1, mix({{7, 0}, {9, 60}}));
  s.fill(1, 2, mix({{9, 0}, {7, 60}}));
  s.fill(2, 0, mix({{8, 10}, {8, 50}}));
  return s.write("/vsimem/" + name + ".tif");
}

float heat(const geo::HeatRaster& h, int r, int c) { return h.heat[size_t(r) * 3 + c]; }
std::string cls(const geo::HeatRaster& h, int r, int c) {
  const uint8_t i = h.class_index[size_t(r) * 3 + c];
  return i == geo::kClassNoData ? "-" : h.class_names[i];
}

}  // namespace

TEST(LandCover, MajorityGivesExactTableHeats) {
  const auto h = heat_from_landcover(synthetic("maj"), grid3x3(), load_landcover_table("worldcover"), {});
  EXPECT_FLOAT_EQ(heat(h, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(heat(h, 0, 1), 0.4f);
  EXPECT_EQ(cls(h, 0, 1), "tree");
  EXPECT_FLOAT_EQ(heat(h, 0, 2), 0.6f);
  EXPECT_EQ(cls(h, 0, 2), "grass");
  EXPECT_FLOAT_EQ(heat(h, 1, 0), geo::kHeatNoData);  // all no-data
  EXPECT_EQ(cls(h, 1, 0), "-");
  EXPECT_FLOAT_EQ(heat(h, 1, 1), 0.6f);              // 9/16 valid: kept
  EXPECT_FLOAT_EQ(heat(h, 1, 2), geo::kHeatNoData);  // 7/16 valid: below 0.5
  EXPECT_FLOAT_EQ(heat(h, 2, 0), 1.0f);              // 8/8 tie goes to the higher heat
  EXPECT_EQ(cls(h, 2, 0), "built-up");
  EXPECT_FLOAT_EQ(heat(h, 2, 2), 0.2f);
  EXPECT_EQ(h.grid.rows, 3);
  EXPECT_EQ(h.class_names.size(), 11u);
}

TEST(LandCover, MeanAndMax) {
  LandCoverOptions o;
  o.reduce = Reduce::Mean;
  const auto mean = heat_from_landcover(synthetic("mean"), grid3x3(), load_landcover_table("worldcover"), o);
  EXPECT_FLOAT_EQ(heat(mean, 0, 1), float((10 * 0.4 + 6 * 0.2) / 16));
  EXPECT_FLOAT_EQ(heat(mean, 0, 2), float((9 * 0.6 + 7 * 1.0) / 16));
  EXPECT_FLOAT_EQ(heat(mean, 2, 0), 0.7f);
  EXPECT_EQ(cls(mean, 0, 2), "grass");  // class stays the majority
  o.reduce = Reduce::Max;
  const auto max = heat_from_landcover(synthetic("max"), grid3x3(), load_landcover_table("worldcover"), o);
  EXPECT_FLOAT_EQ(heat(max, 0, 1), 0.4f);
  EXPECT_FLOAT_EQ(heat(max, 0, 2), 1.0f);
  EXPECT_EQ(cls(max, 0, 2), "built-up");
}

TEST(LandCover, RasterInAnotherCrsIsWarpedWithNearestNeighbour) {
  // The same 10 m raster reprojected to WGS84 by GDAL, then mapped back onto the UTM grid:
  // nearest neighbour keeps codes as codes (no 35 from averaging 10 and 60).
  const std::string src = synthetic("warp-src");
  geo::DatasetPtr in(GDALDataset::Open(src.c_str(), GDAL_OF_RASTER));
  CPLStringList args;
  for (const char* a : {"-t_srs", "EPSG:4326", "-r", "near", "-of", "GTiff"}) args.AddString(a);
  const std::unique_ptr<GDALWarpAppOptions, decltype(&GDALWarpAppOptionsFree)> wo(
      GDALWarpAppOptionsNew(args.List(), nullptr), &GDALWarpAppOptionsFree);
  GDALDatasetH h = GDALDataset::ToHandle(in.get());
  geo::DatasetPtr out(GDALDataset::FromHandle(GDALWarp("/vsimem/warp-4326.tif", nullptr, 1, &h, wo.get(), nullptr)));
  ASSERT_NE(out, nullptr);
  out.reset();  // written
  const auto hr = heat_from_landcover("/vsimem/warp-4326.tif", grid3x3(), load_landcover_table("worldcover"), {});
  EXPECT_FLOAT_EQ(heat(hr, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(heat(hr, 2, 2), 0.2f);
  for (float v : hr.heat) EXPECT_TRUE(v == -1.0f || v == 0.2f || v == 0.4f || v == 0.6f || v == 1.0f) << v;
}

TEST(LandCover, UnknownCodesAreListed) {
  Synth s;
  s.fill(0, 0, mix({{16, 33}}));
  const std::string path = s.write("/vsimem/unknown.tif");
  try {
    heat_from_landcover(path, grid3x3(), load_landcover_table("worldcover"), {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("33 (16 samples)"), std::string::npos) << e.what();
  }
}

TEST(LandCover, ReduceNames) {
  EXPECT_EQ(parse_reduce("mean"), Reduce::Mean);
  EXPECT_THROW(parse_reduce("median"), Error);
}
