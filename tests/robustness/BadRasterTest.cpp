// Bad and unusual images given to info, tile and classify: every refusal has its exit code,
// one ERROR line naming the file and the problem, and leaves the folder untouched; the
// unusual-but-valid ones (one band, 16-bit, float, tiny) work.
#include <gtest/gtest.h>

#include <filesystem>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

// The same image through each command that reads images.
std::vector<std::string> command_on(const std::string& command, const std::string& image) {
  if (command == "info") return {"info", image};
  if (command == "tile") return {"tile", image, "-o", "cells.gpkg"};
  return {"classify", image, "--labels", sample_labels(), "-o", "heat.tif"};
}

class BadRaster : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { dir_ = temp_dir("bad-raster-" + GetParam()); }
  std::string at(const std::string& name) const { return dir_ + "/" + name; }
  ::testing::AssertionResult refuses(const std::string& name, int code, std::vector<std::string> words) {
    words.insert(words.begin(), name);
    return refused_without_trace(dir_, command_on(GetParam(), name), code, words);
  }
  std::string dir_;
};

TEST_P(BadRaster, MissingFile) { EXPECT_TRUE(refuses("missing.tif", 3, {"no such file"})); }

TEST_P(BadRaster, Directory) {
  fs::create_directories(at("folder.tif"));
  EXPECT_TRUE(refuses("folder.tif", 3, {"directory"}));
}

TEST_P(BadRaster, TextFileNamedTif) {
  write_text(at("notes.tif"), "these are field notes, not an image\n");
  EXPECT_TRUE(refuses("notes.tif", 3, {"not a raster"}));
}

TEST_P(BadRaster, ZeroSizeFile) {
  write_text(at("empty.tif"), "");
  EXPECT_TRUE(refuses("empty.tif", 3, {"not a raster"}));
}

TEST_P(BadRaster, TruncatedGeoTiff) {
  fs::copy_file(sample_image(), at("cut.tif"));
  fs::resize_file(at("cut.tif"), fs::file_size(at("cut.tif")) / 2);
  EXPECT_TRUE(refuses("cut.tif", 3, {"truncated"}));
}

TEST_P(BadRaster, TruncatedByShell) {
  fs::copy_file(sample_image(), at("cut2.tif"));
  ASSERT_EQ(run_shell("truncate -s 20000 " + shell_quote(at("cut2.tif"))).exit_code, 0);
  EXPECT_TRUE(refuses("cut2.tif", 3, {"cut2.tif"}));
}

TEST_P(BadRaster, NoGeotransform) {
  RasterSpec s;
  s.set_geotransform = false;
  make_raster(at("nogeo.tif"), s);
  EXPECT_TRUE(refuses("nogeo.tif", 4, {"no georeferencing"}));
}

TEST_P(BadRaster, RotatedGeotransform) {
  RasterSpec s;
  s.geotransform = {792988, 5, 0.5, 2050382, 0.5, -5};
  make_raster(at("rotated.tif"), s);
  EXPECT_TRUE(refuses("rotated.tif", 4, {"rotated"}));
}

TEST_P(BadRaster, SouthUpGeotransform) {
  RasterSpec s;
  s.geotransform = {792988, 5, 0, 2050382, 0, 5};
  make_raster(at("southup.tif"), s);
  EXPECT_TRUE(refuses("southup.tif", 4, {"south-up"}));
}

TEST_P(BadRaster, NoCrs) {
  RasterSpec s;
  s.srs = "";
  make_raster(at("nocrs.tif"), s);
  EXPECT_TRUE(refuses("nocrs.tif", 4, {"no crs"}));
}

TEST_P(BadRaster, LocalEngineeringCrs) {
  RasterSpec s;
  s.srs = "LOCAL_CS[\"site grid\",UNIT[\"metre\",1]]";
  make_raster(at("local.tif"), s);
  EXPECT_TRUE(refuses("local.tif", 5, {"crs"}));
}

TEST_P(BadRaster, BrokenCrsInVrt) {
  // A VRT whose SRS GDAL cannot parse: opened without a CRS.
  write_text(at("broken.vrt"),
             "<VRTDataset rasterXSize=\"100\" rasterYSize=\"100\">\n"
             "  <SRS>EPSG:99999999</SRS>\n"
             "  <GeoTransform>792988, 5, 0, 2050382, 0, -5</GeoTransform>\n"
             "  <VRTRasterBand dataType=\"Byte\" band=\"1\"/>\n"
             "</VRTDataset>\n");
  EXPECT_TRUE(refuses("broken.vrt", 4, {"crs"}));
}

TEST_P(BadRaster, CrsOutsideUtmLatitudes) {
  RasterSpec s;
  s.srs = "EPSG:4326";
  s.geotransform = {10, 0.0001, 0, 89.99, 0, -0.0001};
  make_raster(at("pole.tif"), s);
  EXPECT_TRUE(refuses("pole.tif", 5, {"latitude"}));
}

TEST_P(BadRaster, HugeDeclaredSizeSparseFile) {
  // 200000 x 200000 px declared, a few MB on disk: refused before any pixel is read.
  RasterSpec s;
  s.width = s.height = 200000;
  s.fill = 0;
  s.options = {"SPARSE_OK=TRUE", "TILED=YES", "BLOCKXSIZE=1024", "BLOCKYSIZE=1024"};
  make_raster(at("huge.tif"), s);
  ASSERT_LT(fs::file_size(at("huge.tif")), 100u << 20);
  EXPECT_TRUE(refuses("huge.tif", 4, {"too large"}));
}

TEST_P(BadRaster, CellSizeUnitTypo) {
  auto args = command_on(GetParam(), sample_image());
  args.insert(args.end(), {"--cell-size", "40mtr"});
  EXPECT_TRUE(refused_without_trace(dir_, args, 2, {"--cell-size", "40mtr", "unit"}));
}

TEST_P(BadRaster, CellSizeZeroAndNegative) {
  for (const std::string v : {"0", "-40", "-40m"}) {
    auto args = command_on(GetParam(), sample_image());
    args.push_back("--cell-size=" + v);
    EXPECT_TRUE(refused_without_trace(dir_, args, 2, {"--cell-size"})) << v;
  }
}

TEST_P(BadRaster, CellsMuchSmallerThanPixels) {
  auto args = command_on(GetParam(), sample_image());
  args.insert(args.end(), {"--cell-size", "0.5m"});
  EXPECT_TRUE(refused_without_trace(dir_, args, 2, {"rgbn.tif", "pixel"}));
}

INSTANTIATE_TEST_SUITE_P(Commands, BadRaster, ::testing::Values("info", "tile", "classify"));

TEST(ExistingOutput, KeptWithoutOverwrite) {
  for (const std::string command : {"tile", "classify"}) {
    const std::string dir = temp_dir("existing-" + command);
    const std::string out = command == "tile" ? "cells.gpkg" : "heat.tif";
    write_text(dir + "/" + out, "previous result\n");
    EXPECT_TRUE(refused_without_trace(dir, command_on(command, sample_image()), 7, {out, "--overwrite"})) << command;
  }
}

// --- unusual but valid images: must work -------------------------------------------------

class UnusualRaster : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = temp_dir("unusual-raster"); }
  std::string translate(const std::string& name, const std::string& options) {
    const std::string out = dir_ + "/" + name;
    const auto r = run_shell("gdal_translate -q " + options + " " + shell_quote(sample_image()) + " " + shell_quote(out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  void all_commands_work(const std::string& image) {
    EXPECT_TRUE(succeeds({"info", image}));
    EXPECT_TRUE(succeeds({"tile", "-q", image, "-o", image + ".cells.gpkg"}));
    // The fixture's smaller label set: these tests are about reading the image, not training.
    EXPECT_TRUE(succeeds({"classify", "-q", image, "--labels", haiti().small_labels, "-o", image + ".heat.tif"}));
    EXPECT_TRUE(file_exists(image + ".cells.gpkg"));
    EXPECT_TRUE(file_exists(image + ".heat.tif"));
  }
  std::string dir_;
};

TEST_F(UnusualRaster, SingleBand) { all_commands_work(translate("gray.tif", "-b 1")); }
TEST_F(UnusualRaster, SixteenBit) { all_commands_work(translate("u16.tif", "-ot UInt16 -scale 0 255 0 65535")); }
TEST_F(UnusualRaster, Float32) { all_commands_work(translate("f32.tif", "-ot Float32 -scale 0 255 0 1")); }
TEST_F(UnusualRaster, StripedNotTiled) { all_commands_work(translate("striped.tif", "-co TILED=NO")); }

TEST_F(UnusualRaster, SmallerThanOneCellGivesOneCell) {
  RasterSpec s;
  s.width = s.height = 3;
  make_raster(dir_ + "/tiny.tif", s);
  const auto run = run_bounded({"tile", "-q", dir_ + "/tiny.tif", "-o", "-"});
  ASSERT_TRUE(finished_cleanly(run));
  ASSERT_EQ(run.r.exit_code, 0) << run.r.err;
  EXPECT_NE(run.r.out.find("\"row\": 0"), std::string::npos) << run.r.out.substr(0, 300);
  const auto info = run_bounded({"info", dir_ + "/tiny.tif"});
  EXPECT_NE(info.r.out.find("\"cells\":1"), std::string::npos) << info.r.out;
}

TEST_F(UnusualRaster, AllNoDataIsRefusedByClassify) {
  const std::string img = translate("blank.tif", "-scale 0 255 0 0 -a_nodata 0");
  EXPECT_TRUE(refused_without_trace(dir_, {"classify", img, "--labels", sample_labels(), "-o", "heat.tif"}, 4,
                                    {"blank.tif", "valid pixels"}));
}

}  // namespace
