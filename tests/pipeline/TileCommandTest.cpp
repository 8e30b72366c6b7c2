// `heatcover tile` run as a process on the six real scenes, checked with independent
// clients: ogrinfo, check-outputs, OGR reading the files back, PROJ's geodesic.
#include <cpl_json.h>
#include <geodesic.h>
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <regex>

#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::test;

namespace {

const char* const kScenes[] = {
    "haiti_rgbn_geowombat/rgbn.tif",
    "naip_north_dakota_opengeos/m_4709963_se_14_1_20200831.tif",
    "naip_north_dakota_opengeos/m_4709963_se_14_1_20090818.tif",
    "swellendam_aerial_qgis/3420B_2010_328_RGB_LATLNG.tif",
    "atlanta_spacenet_solaris/sample_geotiff.tif",
    "netherlands_aerial_deepforest/test_tiled.tif",
    "manila_oam_deepforest/5b90f92da0d7280005fab355_4310.tif",
};

std::string scene(const std::string& rel) { return std::string(HEATCOVER_TEST_DATA) + "/imagery/" + rel; }

CPLJSONObject info_json(const std::string& image) {
  const RunResult r = run_heatcover({"info", image});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.LoadMemory(r.out)) << r.out;
  return doc.GetRoot();
}

long long ogrinfo_feature_count(const std::string& path) {
  const RunResult r = run_shell("ogrinfo -ro -so -al " + shell_quote(path));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  if (!std::regex_search(r.out, m, std::regex("Feature Count: ([0-9]+)"))) return -1;
  return std::stoll(m[1]);
}

double geodesic_area(const OGRLinearRing& ring) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1 / 298.257223563);
  std::vector<double> lats, lons;
  for (int i = 0; i + 1 < ring.getNumPoints(); ++i) {  // open ring
    lons.push_back(ring.getX(i));
    lats.push_back(ring.getY(i));
  }
  double area = 0, perimeter = 0;
  geod_polygonarea(&g, lats.data(), lons.data(), static_cast<int>(lats.size()), &area, &perimeter);
  return std::fabs(area);
}

double geodesic_distance(double lon1, double lat1, double lon2, double lat2) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1 / 298.257223563);
  double s = 0;
  geod_inverse(&g, lat1, lon1, lat2, lon2, &s, nullptr, nullptr);
  return s;
}

// Every scene's GeoPackage (TileScene), and a GeoJSON for each way to the grid CRS (projected UTM in
// WGS84 and NAD83, geographic to UTM south, World Mercator to UTM, a national grid) pass
// check-outputs. check-outputs' GeoJSON checks take about 1 s of CPU per 1000 cells, so
// scenes of more than 1000 cells (Haiti 3315, NAIP 10 647, Swellendam 13 715) are cut to a
// top-left window of about 1000 cells with gdal_translate -srcwin first: the crop keeps
// the scene's CRS and georeferencing, which is what the GeoJSON path depends on. The 2009
// NAIP tile shares the 2020 tile's CRS.
::testing::AssertionResult check_outputs_accept(const std::string& image, const std::string& full_geojson,
                                                const std::string& gpkg, const CPLJSONObject& info,
                                                const std::string& dir) {
  std::string files = " " + shell_quote(gpkg);
  const bool with_geojson = image.find("20090818") == std::string::npos;
  if (with_geojson) {
    std::string geojson = full_geojson;
    const double cells = double(info.GetObj("grid").GetLong("cells"));
    if (cells > 1000) {
      const double side = std::sqrt(1000 / cells);
      const long w = long(info.GetObj("size").GetLong("width") * side);
      const long h = long(info.GetObj("size").GetLong("height") * side);
      const std::string crop = dir + "/crop.tif";
      const RunResult c = run_shell("gdal_translate -q -srcwin 0 0 " + std::to_string(w) + " " + std::to_string(h) +
                                    " " + shell_quote(image) + " " + shell_quote(crop));
      if (c.exit_code != 0) return ::testing::AssertionFailure() << "gdal_translate: " << c.err;
      geojson = dir + "/crop.geojson";
      const RunResult g = run_heatcover({"tile", crop, "-o", geojson, "-q"});
      if (g.exit_code != 0) return ::testing::AssertionFailure() << "tile of the crop: " << g.err;
      const long long n = ogrinfo_feature_count(geojson);
      if (n <= 0) return ::testing::AssertionFailure() << "the crop's GeoJSON has " << n << " cells";
    }
    files += " " + shell_quote(geojson);
  }
  const RunResult c = run_shell(shell_quote(std::string(HEATCOVER_CHECK_OUTPUTS)) + files);
  // The GeoJSON validator's summary line (the GeoPackage check prints nothing when it passes).
  if (c.exit_code != 0 || (with_geojson && (c.out + c.err).find("0 errors") == std::string::npos))
    return ::testing::AssertionFailure() << "check-outputs exit " << c.exit_code << ": " << c.out << c.err;
  return ::testing::AssertionSuccess();
}

class TileScene : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(TileScene, TrueFortyMetreCellsCoveringTheImage) {
  geo::init_gdal();
  const std::string image = scene(GetParam());
  const std::string dir = temp_dir("tile-scene");
  const std::string gj = dir + "/cells.geojson", gpkg = dir + "/cells.gpkg";
  const CPLJSONObject info = info_json(image);
  const long long rows = info.GetInteger("grid/rows"), cols = info.GetInteger("grid/cols");
  ASSERT_GT(rows * cols, 0);
  EXPECT_EQ(info.GetLong("grid/cells"), rows * cols);

  RunResult r = run_heatcover({"tile", image, "-o", gj, "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // -q
  r = run_heatcover({"tile", image, "-o", gpkg, "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // info and tile agree; ogrinfo reads both.
  EXPECT_EQ(ogrinfo_feature_count(gj), rows * cols);
  EXPECT_EQ(ogrinfo_feature_count(gpkg), rows * cols);

  // GeoJSON: RFC 7946, cells of 1600 m^2 +- 1% on the ellipsoid, lon/lat at the centre.
  const std::string text = read_file(gj);
  EXPECT_EQ(text.find("\"crs\""), std::string::npos);
  geo::DatasetPtr ds(GDALDataset::Open(gj.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* layer = ds->GetLayer(0);
  std::vector<std::unique_ptr<OGRGeometry>> with_data;
  double min_area = 1e18, max_area = 0;
  long long n = 0;
  for (auto& f : *layer) {
    const OGRPolygon* poly = f->GetGeometryRef()->toPolygon();
    const OGRLinearRing* ring = poly->getExteriorRing();
    ASSERT_EQ(ring->getNumPoints(), 5);
    const double a = geodesic_area(*ring);
    min_area = std::min(min_area, a);
    max_area = std::max(max_area, a);
    double mx = 0, my = 0;
    for (int i = 0; i < 4; ++i) mx += ring->getX(i) / 4, my += ring->getY(i) / 4;
    const double lon = f->GetFieldAsDouble("lon"), lat = f->GetFieldAsDouble("lat");
    EXPECT_LT(geodesic_distance(lon, lat, mx, my), 0.5) << f->GetFieldAsInteger("row") << "," << f->GetFieldAsInteger("col");
    const double vf = f->GetFieldAsDouble("valid_fraction");
    EXPECT_GE(vf, 0.0);
    EXPECT_LE(vf, 1.0);
    if (vf > 0) with_data.emplace_back(poly->clone());
    ++n;
  }
  EXPECT_EQ(n, rows * cols);
  EXPECT_NEAR(min_area, 1600, 16) << GetParam();
  EXPECT_NEAR(max_area, 1600, 16) << GetParam();

  // The cells cover the image footprint: points just inside the image's corners and
  // edge midpoints fall in a cell with data.
  geo::DatasetPtr img(GDALDataset::Open(image.c_str(), GDAL_OF_RASTER));
  double gt[6];
  ASSERT_EQ(img->GetGeoTransform(gt), CE_None);
  OGRSpatialReference isrs(*img->GetSpatialRef());
  isrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference ll = geo::wgs84();
  geo::TransformPtr to_ll(OGRCreateCoordinateTransformation(&isrs, &ll));
  const double W = img->GetRasterXSize(), H = img->GetRasterYSize();
  for (double fx : {0.5 / W, 0.5, 1 - 0.5 / W})
    for (double fy : {0.5 / H, 0.5, 1 - 0.5 / H}) {
      double x = gt[0] + fx * W * gt[1], y = gt[3] + fy * H * gt[5];
      ASSERT_TRUE(to_ll->Transform(1, &x, &y));
      OGRPoint p(x, y);
      bool inside = false;
      for (const auto& g : with_data) inside = inside || g->Contains(&p);
      EXPECT_TRUE(inside) << GetParam() << " point " << fx << "," << fy;
    }

  // GeoPackage: grid CRS, centres are the polygon centroids, lon/lat their WGS84 image.
  geo::DatasetPtr dg(GDALDataset::Open(gpkg.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(dg);
  OGRLayer* lg = dg->GetLayer(0);
  OGRSpatialReference gsrs(*lg->GetSpatialRef());
  gsrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  EXPECT_EQ(std::string(gsrs.GetAuthorityName(nullptr)) + ":" + gsrs.GetAuthorityCode(nullptr),
            info.GetString("grid/crs/id"));
  geo::TransformPtr g_to_ll(OGRCreateCoordinateTransformation(&gsrs, &ll));
  const double ox = info.GetDouble("grid/origin_x"), oy = info.GetDouble("grid/origin_y");
  for (auto& f : *lg) {
    OGRPoint c;
    ASSERT_EQ(f->GetGeometryRef()->Centroid(&c), OGRERR_NONE);
    const double cx = f->GetFieldAsDouble("center_x"), cy = f->GetFieldAsDouble("center_y");
    EXPECT_NEAR(c.getX(), cx, 1e-6);
    EXPECT_NEAR(c.getY(), cy, 1e-6);
    EXPECT_NEAR(cx, ox + (f->GetFieldAsInteger("col") + 0.5) * 40, 1e-6);
    EXPECT_NEAR(cy, oy - (f->GetFieldAsInteger("row") + 0.5) * 40, 1e-6);
    EXPECT_NEAR(f->GetGeometryRef()->toPolygon()->get_Area(), 1600, 1e-6);
    double x = cx, y = cy;
    ASSERT_TRUE(g_to_ll->Transform(1, &x, &y));
    EXPECT_NEAR(f->GetFieldAsDouble("lon"), x, 1e-9);
    EXPECT_NEAR(f->GetFieldAsDouble("lat"), y, 1e-9);
  }
  dg.reset();

  // check-outputs accepts the scene's GeoPackage and (but for the 2009 NAIP tile) a GeoJSON.
  EXPECT_TRUE(check_outputs_accept(image, gj, gpkg, info, dir)) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(RealScenes, TileScene, ::testing::ValuesIn(kScenes));

TEST(TileCommand, GeoJsonOnStdout) {
  const RunResult r = run_heatcover({"tile", scene(kScenes[0]), "-o", "-", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(r.out));
  EXPECT_EQ(doc.GetRoot().GetString("type"), "FeatureCollection");
  EXPECT_EQ(doc.GetRoot().GetArray("features").Size(), 51 * 65);
  // Also through a pipe from stdin.
  const RunResult p = run_shell(shell_quote(HEATCOVER_BIN) + " tile - -o - -q < " +
                                shell_quote(scene(kScenes[0])) + " | ogrinfo -ro -so -al /vsistdin/");
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("Feature Count: 3315"), std::string::npos) << p.out;
}

TEST(TileCommand, OptionsCellSizeTargetSrsConfigFileProgress) {
  const std::string dir = temp_dir("tile-options");
  const std::string haiti = scene(kScenes[0]);
  // 80 m cells, given in km: 2575 x 2015 m -> 33 x 26.
  RunResult r = run_heatcover({"tile", haiti, "-o", dir + "/a.gpkg", "--cell-size", "0.08km", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ogrinfo_feature_count(dir + "/a.gpkg"), 33 * 26);
  // The same from an INI file.
  {
    FILE* f = std::fopen((dir + "/tile.ini").c_str(), "w");
    std::fputs("cell-size = 80m\nquiet = true\n", f);
    std::fclose(f);
  }
  r = run_heatcover({"tile", haiti, "-o", dir + "/b.gpkg", "--config-file", dir + "/tile.ini"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(ogrinfo_feature_count(dir + "/b.gpkg"), 33 * 26);
  // -t_srs: the neighbouring UTM zone.
  r = run_heatcover({"tile", haiti, "-o", dir + "/c.gpkg", "-t_srs", "EPSG:32619", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunResult info = run_shell("ogrinfo -ro -so -al " + shell_quote(dir + "/c.gpkg"));
  EXPECT_NE(info.out.find("UTM zone 19N"), std::string::npos) << info.out;
  // --progress draws GDAL-style progress on stderr; stdout stays data only.
  r = run_heatcover({"tile", haiti, "-o", "-", "--progress"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("0...10...20"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("done"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.rfind("{", 0), 0u);
  // -of forces the driver.
  r = run_heatcover({"tile", haiti, "-o", dir + "/d.dat", "-of", "FlatGeobuf", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ogrinfo_feature_count(dir + "/d.dat"), 51 * 65);
}

TEST(TileCommand, Help) {
  const RunResult r = run_heatcover({"tile", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"Usage: heatcover tile", "--cell-size", "--t_srs", "--overwrite", "--co",
                        "--of", "--config-file", "--progress", "--quiet"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

// Bad inputs: the documented exit code, a one-line message naming the stage and the
// file, and no output file left behind.
namespace {
void expect_refused(const std::vector<std::string>& args, int code, const std::string& fragment,
                    const std::string& dir) {
  const auto before = list_dir(dir);
  const RunResult r = run_heatcover(args);
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(r.err.rfind("ERROR: tile: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(list_dir(dir), before);
}
}  // namespace

TEST(TileCommand, BadInputs) {
  geo::init_gdal();
  const std::string dir = temp_dir("tile-bad");
  const std::string in = temp_dir("tile-bad-inputs");
  const std::string haiti = scene(kScenes[0]);
  const std::string out = dir + "/cells.gpkg";

  expect_refused({"tile", in + "/missing.tif", "-o", out}, 3, in + "/missing.tif: no such file", dir);

  const std::string text = in + "/notes.tif";
  {
    FILE* f = std::fopen(text.c_str(), "w");
    std::fputs("these are not pixels\n", f);
    std::fclose(f);
  }
  expect_refused({"tile", text, "-o", out}, 3, "not a raster", dir);

  const std::string plain = in + "/plain.tif";
  {
    geo::DatasetPtr ds(GetGDALDriverManager()->GetDriverByName("GTiff")->Create(plain.c_str(), 20, 20, 1, GDT_Byte, nullptr));
  }
  expect_refused({"tile", plain, "-o", out}, 4, plain + ": no georeferencing", dir);

  const std::string rotated = in + "/rotated.tif";
  {
    geo::DatasetPtr ds(GetGDALDriverManager()->GetDriverByName("GTiff")->Create(rotated.c_str(), 20, 20, 1, GDT_Byte, nullptr));
    double gt[6] = {500000, 4, 1, 4000000, 1, -4};
    ds->SetGeoTransform(gt);
    OGRSpatialReference s;
    s.importFromEPSG(32633);
    ds->SetSpatialRef(&s);
  }
  expect_refused({"tile", rotated, "-o", out}, 4, "rotated", dir);

  // A truncated GeoTIFF opens but its pixels cannot be read.
  const std::string truncated = in + "/truncated.tif";
  {
    const std::string bytes = read_file(haiti);
    FILE* f = std::fopen(truncated.c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size() / 2, f);
    std::fclose(f);
  }
  expect_refused({"tile", truncated, "-o", out}, 3, truncated + ": cannot read its pixels", dir);

  expect_refused({"tile", haiti, "-o", out, "--cell-size", "0"}, 2, "cell-size", dir);
  expect_refused({"tile", haiti, "-o", out, "--cell-size", "-40m"}, 2, "cell-size", dir);
  expect_refused({"tile", haiti, "-o", out, "--cell-size", "40 parsecs"}, 2, "cell-size", dir);
  expect_refused({"tile", haiti, "-o", out, "--cell-size", "40km"}, 2, "10 km", dir);  // 40m mistyped
  expect_refused({"tile", haiti, "-o", out, "-t_srs", "EPSG:4326"}, 5, "not a projected CRS", dir);
  expect_refused({"tile", haiti, "-o", dir + "/cells.txt"}, 2, "extension", dir);
  expect_refused({"tile", haiti}, 2, "missing -o", dir);
  expect_refused({"tile", haiti, "-o", in + "/no/such/folder/cells.gpkg"}, 7, "", dir);

  // An existing output is not touched without --overwrite.
  const std::string existing = dir + "/existing.geojson";
  {
    FILE* f = std::fopen(existing.c_str(), "w");
    std::fputs("precious", f);
    std::fclose(f);
  }
  expect_refused({"tile", haiti, "-o", existing}, 7, existing, dir);
  EXPECT_EQ(read_file(existing), "precious");
  const RunResult ok = run_heatcover({"tile", haiti, "-o", existing, "--overwrite", "-q"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ogrinfo_feature_count(existing), 51 * 65);
  EXPECT_EQ(list_dir(dir).size(), 1u);  // no temporary left beside it
}

TEST(TileCommand, SrcNodataMarksManilasBlackWedge) {
  // The Manila scene's top-left wedge is black fill without a no-data tag.
  const std::string manila = scene(kScenes[6]);
  auto valid_sum = [&](const std::vector<std::string>& extra, double* top_left) {
    std::vector<std::string> args = {"tile", manila, "-o", "-", "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_heatcover(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    CPLJSONDocument doc;
    EXPECT_TRUE(doc.LoadMemory(r.out));
    double sum = 0;
    for (const auto& f : doc.GetRoot().GetArray("features")) {
      const double vf = f.GetDouble("properties/valid_fraction");
      sum += vf;
      if (f.GetInteger("properties/row") == 0 && f.GetInteger("properties/col") == 0) *top_left = vf;
    }
    return sum;
  };
  double tl_plain = -1, tl_nodata = -1;
  const double plain = valid_sum({}, &tl_plain);
  const double nodata = valid_sum({"--src-nodata", "0"}, &tl_nodata);
  EXPECT_GT(tl_plain, 0.0);
  EXPECT_EQ(tl_nodata, 0.0);
  EXPECT_LT(nodata, plain * 0.95);
  const RunResult bad = run_heatcover({"tile", manila, "-o", "-", "--src-nodata", "black"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("src-nodata"), std::string::npos);
}
