// Bad vector inputs: labels for classify, no-fly zones and launch points for plan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

// Two labelled squares inside the Haiti sample (building in the north-west, water south-east).
const char* kPolygonNW = "[[[-72.224,18.5236],[-72.221,18.5236],[-72.221,18.5226],[-72.224,18.5226],[-72.224,18.5236]]]";
const char* kPolygonSE = "[[[-72.215,18.515],[-72.212,18.515],[-72.212,18.513],[-72.215,18.513],[-72.215,18.515]]]";

std::string feature(const std::string& cls, const std::string& type, const std::string& coords) {
  return "{\"type\":\"Feature\",\"properties\":{\"class\":\"" + cls + "\"},\"geometry\":{\"type\":\"" + type +
         "\",\"coordinates\":" + coords + "}}";
}
std::string collection(const std::vector<std::string>& features) {
  std::string s = "{\"type\":\"FeatureCollection\",\"features\":[";
  for (size_t i = 0; i < features.size(); ++i) s += (i ? "," : "") + features[i];
  return s + "]}\n";
}

class BadLabels : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = temp_dir("bad-labels"); }
  std::string at(const std::string& n) const { return dir_ + "/" + n; }
  ::testing::AssertionResult refuses(const std::string& labels, int code, std::vector<std::string> words,
                                     std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"classify", sample_image(), "--labels", labels, "-o", "heat.tif"};
    args.insert(args.end(), extra.begin(), extra.end());
    words.insert(words.begin(), labels);
    return refused_without_trace(dir_, args, code, words);
  }
  std::string dir_;
};

TEST_F(BadLabels, MissingFile) { EXPECT_TRUE(refuses("nolabels.geojson", 3, {"no such file"})); }

TEST_F(BadLabels, GarbageBytes) {
  std::mt19937 rng(7);
  std::string junk(4096, '\0');
  for (auto& c : junk) c = char(rng());
  write_text(at("junk.gpkg"), junk);
  write_text(at("junk.geojson"), junk);
  EXPECT_TRUE(refuses("junk.gpkg", 3, {"not a vector"}));
  EXPECT_TRUE(refuses("junk.geojson", 3, {"not a vector"}));
}

TEST_F(BadLabels, MissingLayer) {
  fs::copy_file(sample_labels(), at("l.geojson"));
  EXPECT_TRUE(refuses("l.geojson", 4, {"layer", "roads"}, {"--labels-layer", "roads"}));
}

TEST_F(BadLabels, MissingField) {
  fs::copy_file(sample_labels(), at("l.geojson"));
  EXPECT_TRUE(refuses("l.geojson", 4, {"field", "landuse"}, {"--class-field", "landuse"}));
}

TEST_F(BadLabels, EmptyLayer) {
  write_text(at("empty.geojson"), "{\"type\":\"FeatureCollection\",\"features\":[]}\n");
  EXPECT_TRUE(refuses("empty.geojson", 4, {"empty"}));
  // A GeoPackage layer that has the class field but no feature.
  ASSERT_EQ(run_shell("cd " + shell_quote(dir_) + " && ogr2ogr -f GPKG empty.gpkg " + shell_quote(sample_labels()) +
                      " -where '1=0' -nln labels").exit_code, 0);
  EXPECT_TRUE(refuses("empty.gpkg", 4, {"empty"}));
}

TEST_F(BadLabels, LinesOutsideTheImage) {
  // Lines label the cells they cross (LabelsTest); lines that cross none are refused.
  write_text(at("lines.geojson"),
             collection({feature("road", "LineString", "[[2.35,48.85],[2.36,48.86]]"),
                         feature("water", "LineString", "[[2.37,48.85],[2.38,48.85]]")}));
  EXPECT_TRUE(refuses("lines.geojson", 4, {"lines.geojson", "outside"}));
}

TEST_F(BadLabels, SelfIntersectingPolygonIsRepaired) {
  const std::string bowtie = "[[[-72.224,18.5236],[-72.221,18.5226],[-72.224,18.5226],[-72.221,18.5236],[-72.224,18.5236]]]";
  write_text(at("bowtie.geojson"), collection({feature("building", "Polygon", bowtie), feature("water", "Polygon", kPolygonSE)}));
  const auto run = run_bounded({"classify", sample_image(), "--labels", at("bowtie.geojson"), "-o", at("heat.tif")});
  ASSERT_TRUE(finished_cleanly(run));
  EXPECT_EQ(run.r.exit_code, 0) << run.r.err;
  EXPECT_NE(run.r.err.find("repaired"), std::string::npos) << run.r.err;
  EXPECT_NE(run.r.err.find("2 classes"), std::string::npos) << run.r.err;  // the bow-tie still labels cells
}

TEST_F(BadLabels, AllOutsideTheImage) {
  write_text(at("far.geojson"), collection({feature("building", "Point", "[2.35,48.85]"),
                                            feature("water", "Point", "[2.36,48.86]")}));
  EXPECT_TRUE(refuses("far.geojson", 4, {"outside"}));
}

TEST_F(BadLabels, UnknownClass) {
  write_text(at("cls.geojson"), collection({feature("lava", "Polygon", kPolygonNW), feature("water", "Polygon", kPolygonSE)}));
  EXPECT_TRUE(refuses("cls.geojson", 4, {"lava", "building"}));
}

TEST_F(BadLabels, SingleClass) {
  write_text(at("one.geojson"), collection({feature("water", "Polygon", kPolygonNW), feature("water", "Polygon", kPolygonSE)}));
  EXPECT_TRUE(refuses("one.geojson", 4, {"2 classes"}));
}

TEST_F(BadLabels, OtherCrsWorks) {
  // The fixture's smaller label set: this is about reading the CRS, not about training.
  ASSERT_EQ(run_shell("ogr2ogr -f GPKG -t_srs EPSG:3857 " + shell_quote(at("l3857.gpkg")) + " " +
                      shell_quote(haiti().small_labels)).exit_code, 0);
  EXPECT_TRUE(succeeds({"classify", "-q", sample_image(), "--labels", at("l3857.gpkg"), "-o", at("heat.tif")}));
}

TEST_F(BadLabels, HundredMegabyteLabelFileGivesAClearOutcome) {
  // About 100 MB of point labels (random points, two classes) inside the sample.
  const std::string path = at("big.geojson");
  {
    std::ofstream out(path, std::ios::binary);
    out << "{\"type\":\"FeatureCollection\",\"features\":[\n";
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> lon(-72.2245, -72.2012), lat(18.5050, 18.5235);
    char buf[256];
    size_t written = 0;
    for (long i = 0; written < 100u << 20; ++i) {
      const int n = std::snprintf(buf, sizeof buf,
                                  "%s{\"type\":\"Feature\",\"properties\":{\"class\":\"%s\",\"id\":%ld},"
                                  "\"geometry\":{\"type\":\"Point\",\"coordinates\":[%.7f,%.7f]}}\n",
                                  i ? "," : "", (i % 3 ? "building" : "water"), i, lon(rng), lat(rng));
      out.write(buf, n);
      written += size_t(n);
    }
    out << "]}\n";
  }
  ASSERT_GE(fs::file_size(path), 100u << 20);
  // Parsing 100 MB of GeoJSON takes OGR about 3 s of CPU; a reader that went quadratic
  // would hang and be killed after kHangTimeoutS (reported as a hang, not as slow).
  const auto run = run_bounded({"classify", sample_image(), "--labels", path, "-o", at("heat.tif")});
  ASSERT_FALSE(run.timed_out()) << run.r.err;
  ASSERT_LT(run.r.exit_code, 128) << run.r.err;
  // Random points label cells of both classes everywhere: conflicting cells are dropped and
  // reported; whatever the outcome it is a clear one.
  if (run.r.exit_code == 0) {
    EXPECT_TRUE(file_exists(at("heat.tif")));
    EXPECT_NE(run.r.err.find("different classes"), std::string::npos) << run.r.err;
  } else {
    EXPECT_EQ(run.r.exit_code, 4) << run.r.err;
    EXPECT_NE(run.r.err.find("big.geojson"), std::string::npos) << run.r.err;
    EXPECT_FALSE(file_exists(at("heat.tif")));
  }
}

// --- no-fly zones and launch files (plan) ------------------------------------------------

// The option must be in `plan --help`: a build without it fails these tests (never skips).
#define REQUIRE_PLAN_OPTION(option) \
  ASSERT_TRUE(command_has_option("plan", option)) << "plan has no " << option << " option"

class BadPlanVectors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("bad-plan-vectors");
    make_good_heat(dir_ + "/heat.tif");
  }
  std::vector<std::string> plan_with(const std::string& option, const std::string& file) const {
    return {"plan", "heat.tif", "-o", "routes.geojson", "--endurance", "3km", "--uavs", "2", option, file};
  }
  std::string dir_;
};

// Heat grid of make_good_heat: 20 x 20 cells of 40 m from (792988, 2050382) in UTM 18N, i.e.
// about lon -72.2243..-72.2167, lat 18.5237..18.5166.
TEST_F(BadPlanVectors, NoFlyMissingFile) {
  REQUIRE_PLAN_OPTION("--no-fly");
  EXPECT_TRUE(refused_without_trace(dir_, plan_with("--no-fly", "zones.gpkg"), 3, {"zones.gpkg", "no such file"}));
}

TEST_F(BadPlanVectors, NoFlyGarbage) {
  REQUIRE_PLAN_OPTION("--no-fly");
  write_text(dir_ + "/zones.geojson", std::string(3000, '\x7f'));
  EXPECT_TRUE(refused_without_trace(dir_, plan_with("--no-fly", "zones.geojson"), 3, {"zones.geojson"}));
}

TEST_F(BadPlanVectors, NoFlyPointsAreWrongGeometry) {
  REQUIRE_PLAN_OPTION("--no-fly");
  write_text(dir_ + "/zones.geojson", collection({feature("x", "Point", "[-72.22,18.52]")}));
  const auto run = run_bounded({"plan", "heat.tif", "-o", "routes.geojson", "--endurance", "3km", "--no-fly", "zones.geojson"},
                               "cd " + shell_quote(dir_) + " &&");
  ASSERT_TRUE(finished_cleanly(run));
  EXPECT_NE(run.r.exit_code, 0) << "a point layer as no-fly zones must be refused: " << run.r.err;
  EXPECT_NE(run.r.err.find("zones.geojson"), std::string::npos) << run.r.err;
}

TEST_F(BadPlanVectors, LaunchInsideNoFlyZone) {
  REQUIRE_PLAN_OPTION("--no-fly");
  write_text(dir_ + "/zones.geojson",
             collection({feature("x", "Polygon", "[[[-72.224,18.5236],[-72.218,18.5236],[-72.218,18.518],[-72.224,18.518],[-72.224,18.5236]]]")}));
  auto args = plan_with("--no-fly", "zones.geojson");
  args.insert(args.end(), {"--launch", "-72.221,18.521"});
  EXPECT_TRUE(refused_without_trace(dir_, args, 6, {"launch"}));
}

TEST_F(BadPlanVectors, LaunchFileMissingAndGarbage) {
  REQUIRE_PLAN_OPTION("--launch-file");
  EXPECT_TRUE(refused_without_trace(dir_, plan_with("--launch-file", "sites.gpkg"), 3, {"sites.gpkg", "no such file"}));
  write_text(dir_ + "/sites.geojson", "\x01\x02garbage");
  EXPECT_TRUE(refused_without_trace(dir_, plan_with("--launch-file", "sites.geojson"), 3, {"sites.geojson"}));
}

TEST_F(BadPlanVectors, LaunchFileOutsideGrid) {
  REQUIRE_PLAN_OPTION("--launch-file");
  write_text(dir_ + "/sites.geojson", collection({feature("x", "Point", "[2.35,48.85]")}));
  EXPECT_TRUE(refused_without_trace(dir_, plan_with("--launch-file", "sites.geojson"), 6, {"outside"}));
}

TEST_F(BadPlanVectors, LaunchFileEmpty) {
  REQUIRE_PLAN_OPTION("--launch-file");
  write_text(dir_ + "/sites.geojson", "{\"type\":\"FeatureCollection\",\"features\":[]}\n");
  const auto run = run_bounded(plan_with("--launch-file", "sites.geojson"), "cd " + shell_quote(dir_) + " &&");
  ASSERT_TRUE(finished_cleanly(run));
  EXPECT_NE(run.r.exit_code, 0);
  EXPECT_NE(run.r.err.find("sites.geojson"), std::string::npos) << run.r.err;
  EXPECT_FALSE(file_exists(dir_ + "/routes.geojson"));
}

}  // namespace
