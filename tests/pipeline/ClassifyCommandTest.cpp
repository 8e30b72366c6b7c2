// CLI tests of `heatcover classify`: the real binary on the Haiti sample, checked with
// gdalinfo, ogrinfo and check-outputs.
#include <gtest/gtest.h>

#include <cpl_json.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover::test;

namespace {
const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kLabels = std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson";

std::string q(const std::string& s) { return shell_quote(s); }

// gdalinfo -json as a CPLJSON document.
CPLJSONObject gdalinfo(const std::string& path, const std::string& extra = "") {
  const RunResult r = run_shell("gdalinfo -json " + extra + " " + q(path));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.LoadMemory(r.out));
  return doc.GetRoot();
}

// The trained run shared by the tests that read its outputs: the CTest fixture `haiti`
// (support/HaitiFixture.hpp) trains the sample once per build for every test program.
struct Trained {
  std::string dir, heat, report, model, cells, probabilities, todo, err;
  int code = -1;
};
const Trained& trained() {
  static const Trained t = [] {
    const HaitiFixture& f = haiti();
    Trained x;
    x.dir = temp_dir("classify-cli");  // copies: gdalinfo -stats writes heat.tif.aux.xml beside them
    const auto copy = [&](const std::string& from, const std::string& name) {
      std::filesystem::copy_file(from, x.dir + "/" + name);
      return x.dir + "/" + name;
    };
    x.heat = copy(f.heat, "heat.tif");
    x.report = copy(f.report, "report.json");
    x.model = copy(f.model, "model.yml");
    x.cells = copy(f.classes, "cells.geojson");
    x.probabilities = copy(f.probabilities, "probabilities.tif");
    x.todo = copy(f.todo, "todo.gpkg");
    x.err = f.classify_stderr;
    x.code = 0;  // haiti() stops the program when classify fails
    return x;
  }();
  return t;
}

std::string checksums(const std::string& tif) {
  const RunResult r = run_shell("gdalinfo -checksum " + q(tif) + " | grep Checksum");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// Runs classify, expects a data error with one line on stderr and no file in out_dir.
void expect_refused(const std::vector<std::string>& args, const std::string& out_dir, const std::string& needle,
                    int code = 4) {
  const RunResult r = run_heatcover(args);
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("ERROR: classify: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_TRUE(list_dir(out_dir).empty()) << "left behind: " << (list_dir(out_dir).empty() ? "" : list_dir(out_dir)[0]);
}

// The values of one band, row-major (gdal_translate -of XYZ).
std::vector<double> band_values(const std::string& tif, int band) {
  const RunResult r = run_shell("gdal_translate -q -b " + std::to_string(band) + " -of XYZ " + q(tif) + " /vsistdout/");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<double> v;
  std::istringstream in(r.out);
  double x, y, z;
  while (in >> x >> y >> z) v.push_back(z);
  return v;
}

// The labelled flag of every cell of a classes-out layer, row-major.
std::vector<double> labelled_flags(const std::string& cells) {
  const RunResult r = run_shell("ogr2ogr -f CSV /vsistdout/ " + q(cells) +
                                " -sql \"SELECT labelled FROM classes ORDER BY row, col\" | tail -n +2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string text = r.out;  // CSV values come quoted: "0"
  text.erase(std::remove(text.begin(), text.end(), '"'), text.end());
  std::replace(text.begin(), text.end(), ',', ' ');
  std::vector<double> v;
  std::istringstream in(text);
  double f;
  while (in >> f) v.push_back(f);
  return v;
}

std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(ClassifyCommand, TrainsAndWritesAHeatRasterOnTheCellGrid) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  // One summary line on stderr leading with the region-fold accuracy, then the cell CV, C and gamma.
  EXPECT_TRUE(std::regex_search(t.err, std::regex("region-fold accuracy [0-9.]+% .*cell CV [0-9.]+% .*C=[0-9.e+-]+ gamma=[0-9.e+-]+"))) << t.err;
  const CPLJSONObject info = gdalinfo(t.heat, "-stats");
  EXPECT_EQ(info.GetArray("size")[0].ToInteger(), 65);
  EXPECT_EQ(info.GetArray("size")[1].ToInteger(), 51);
  const CPLJSONArray gt = info.GetArray("geoTransform");
  EXPECT_DOUBLE_EQ(gt[0].ToDouble(), 792988.0);
  EXPECT_DOUBLE_EQ(gt[1].ToDouble(), 40.0);
  EXPECT_DOUBLE_EQ(gt[3].ToDouble(), 2050382.0);
  EXPECT_DOUBLE_EQ(gt[5].ToDouble(), -40.0);
  EXPECT_NE(info.GetObj("coordinateSystem").GetString("wkt").find("UTM zone 18N"), std::string::npos);
  const CPLJSONArray bands = info.GetArray("bands");
  // Band layout: heat, class, confidence, novelty, each named (gdalinfo and QGIS show it).
  ASSERT_EQ(bands.Size(), 4);
  EXPECT_EQ(bands[0].GetString("description"), "heat");
  EXPECT_EQ(bands[2].GetString("description"), "confidence");
  EXPECT_EQ(bands[3].GetString("description"), "novelty");
  EXPECT_GT(bands[2].GetDouble("minimum"), 0.0);
  EXPECT_LE(bands[2].GetDouble("maximum"), 1.0);
  EXPECT_EQ(bands[0].GetString("type"), "Float32");
  EXPECT_DOUBLE_EQ(bands[0].GetDouble("noDataValue"), -1.0);
  EXPECT_GE(bands[0].GetDouble("minimum"), 0.2);
  EXPECT_LE(bands[0].GetDouble("maximum"), 1.0);
  EXPECT_EQ(bands[1].GetString("description"), "class");
  EXPECT_EQ(bands[1].GetObj("metadata").GetObj("").GetString("CLASS_0"), "building");
  EXPECT_EQ(bands[1].GetObj("metadata").GetObj("").GetString("CLASS_5"), "water");
  EXPECT_EQ(bands[1].GetObj("metadata").GetObj("").GetString("CLASS_6"), "unknown");
}

TEST(ClassifyCommand, ReportHoldsCountsAccuracyConfusionAndParameters) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.Load(t.report));
  const CPLJSONObject r = doc.GetRoot();
  const CPLJSONObject cv = r.GetObj("cross_validation");
  EXPECT_GE(cv.GetDouble("accuracy"), 0.87);  // measured 89.2% (the floor of ClassifyHaiti.CrossValidatedAccuracyAboveFloor)
  EXPECT_GT(cv.GetDouble("C"), 0);
  EXPECT_GT(cv.GetDouble("gamma"), 0);
  EXPECT_EQ(cv.GetInteger("folds"), 5);
  const CPLJSONArray classes = r.GetArray("classes");
  ASSERT_EQ(classes.Size(), 6);
  int labelled = 0;
  for (int i = 0; i < classes.Size(); ++i) {
    labelled += classes[i].GetInteger("labelled_cells");
    // The pond is water's only region; every other class is labelled in several places.
    if (classes[i].GetString("class") == "water")
      EXPECT_EQ(classes[i].GetInteger("labelled_regions"), 1);
    else
      EXPECT_GE(classes[i].GetInteger("labelled_regions"), 3) << classes[i].GetString("class");
    EXPECT_GE(classes[i].GetDouble("recall"), 0.0);
    EXPECT_LE(classes[i].GetDouble("precision"), 1.0);
  }
  EXPECT_EQ(labelled, r.GetObj("grid").GetInteger("labelled_cells"));
  const CPLJSONArray m = cv.GetObj("confusion_matrix").GetArray("matrix");
  ASSERT_EQ(m.Size(), 6);
  int total = 0, diagonal = 0;
  for (int i = 0; i < m.Size(); ++i)
    for (int j = 0; j < m[i].ToArray().Size(); ++j) {
      total += m[i].ToArray()[j].ToInteger();
      if (i == j) diagonal += m[i].ToArray()[j].ToInteger();
    }
  EXPECT_EQ(total, labelled);
  EXPECT_NEAR(double(diagonal) / total, cv.GetDouble("accuracy"), 1e-9);
}

TEST(ClassifyCommand, ClassesOutHasClassHeatRewardLabelled) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const RunResult o = run_shell("ogrinfo -ro -al -so " + q(t.cells));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("Feature Count: 3315"), std::string::npos) << o.out;
  for (const char* f : {"class: String", "heat: Real", "reward: Real", "labelled: Integer(Boolean)", "row: Integer"})
    EXPECT_NE(o.out.find(f), std::string::npos) << f << "\n" << o.out;
  // Rewards follow the paper: r = 10 for heat 1, 10 h - 2 otherwise.
  const RunResult sql = run_shell("ogrinfo -ro -q " + q(t.cells) +
                                  " -dialect SQLite -sql \"SELECT COUNT(*) AS bad FROM classes WHERE heat IS NOT NULL AND "
                                  "NOT ((heat = 1 AND reward = 10) OR (heat < 1 AND ABS(reward - (10*heat-2)) < 1e-6))\"");
  ASSERT_EQ(sql.exit_code, 0) << sql.err;
  EXPECT_NE(sql.out.find("bad (Integer) = 0"), std::string::npos) << sql.out;
  const RunResult lab = run_shell("ogrinfo -ro -q " + q(t.cells) + " -sql \"SELECT COUNT(*) AS n FROM classes WHERE labelled = 1\"");
  EXPECT_TRUE(std::regex_search(lab.out, std::regex("n \\(Integer\\) = [45][0-9][0-9]"))) << lab.out;
  const RunResult check = run_shell(q(HEATCOVER_CHECK_OUTPUTS) + " " + q(t.cells) + " " + q(t.heat));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(ClassifyCommand, SavedModelGivesIdenticalPredictions) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string out = t.dir + "/from-model.tif";
  const RunResult r = run_heatcover({"classify", kImage, "--model", t.model, "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("model "), std::string::npos) << r.err;
  // The training run keeps the analyst's class on labelled cells; everywhere else both
  // runs must predict the same class and heat.
  const std::vector<double> trained_cls = band_values(t.heat, 2), model_cls = band_values(out, 2);
  const std::vector<double> trained_heat = band_values(t.heat, 1), model_heat = band_values(out, 1);
  const std::vector<double> labelled = labelled_flags(t.cells);
  ASSERT_EQ(trained_cls.size(), 3315u);
  ASSERT_EQ(model_cls.size(), trained_cls.size());
  ASSERT_EQ(labelled.size(), trained_cls.size());
  int compared = 0, differ = 0;
  for (size_t i = 0; i < trained_cls.size(); ++i) {
    if (labelled[i] != 0) continue;
    ++compared;
    differ += trained_cls[i] != model_cls[i] || trained_heat[i] != model_heat[i];
  }
  EXPECT_GT(compared, 2500);
  EXPECT_EQ(differ, 0);
}

TEST(ClassifyCommand, LabelsInAnotherCrsAndFormatGiveTheSameResult) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-crs");
  const std::string gpkg = dir + "/labels-3857.gpkg";
  ASSERT_EQ(run_shell("ogr2ogr -t_srs EPSG:3857 " + q(gpkg) + " " + q(kLabels)).exit_code, 0);
  const RunResult r = run_heatcover({"classify", kImage, "--labels", gpkg, "-o", dir + "/heat.tif"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(checksums(dir + "/heat.tif"), checksums(t.heat));
}

TEST(ClassifyCommand, HeatToStdoutIsAStreamableGeoTiff) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-stdout");
  const RunResult r = run_shell(q(HEATCOVER_BIN) + " classify -q " + q(kImage) + " --model " + q(t.model) +
                                " -o - > " + q(dir + "/piped.tif"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const CPLJSONObject info = gdalinfo(dir + "/piped.tif");
  EXPECT_EQ(info.GetArray("size")[0].ToInteger(), 65);
}

TEST(ClassifyCommand, ExistingOutputIsNotReplacedWithoutOverwrite) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-exists");
  const std::string out = write_text(dir + "/heat.tif", "mine");
  const RunResult r = run_heatcover({"classify", kImage, "--model", t.model, "-o", out});
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_EQ(read_file(out), "mine");
  EXPECT_EQ(run_heatcover({"classify", kImage, "--model", t.model, "-o", out, "--overwrite"}).exit_code, 0);
  EXPECT_NE(read_file(out), "mine");
}

TEST(ClassifyCommand, BadLabelsAreRefusedWithOneLine) {
  const std::string in = temp_dir("classify-bad-in");
  const std::string out = temp_dir("classify-bad-out");
  const std::vector<std::string> outputs = {"-o", out + "/heat.tif", "--report", out + "/r.json", "--classes-out",
                                            out + "/c.gpkg", "--save-model", out + "/m.yml"};
  auto run = [&](const std::string& labels, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"classify", kImage, "--labels", labels};
    a.insert(a.end(), outputs.begin(), outputs.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // No class field.
  const std::string nofield = in + "/nofield.geojson";
  ASSERT_EQ(run_shell("ogr2ogr -sql \"SELECT split, note FROM labels\" " + q(nofield) + " " + q(kLabels)).exit_code, 0);
  expect_refused(run(nofield), out, "field 'class' not found (fields: split, note)");
  // An unknown class.
  const std::string unknown = in + "/unknown.geojson";
  ASSERT_EQ(run_shell("ogr2ogr -dialect SQLite -sql \"SELECT CASE WHEN class = 'tree' THEN 'forest' ELSE class END AS class, "
                      "geometry FROM labels\" " +
                      q(unknown) + " " + q(kLabels)).exit_code, 0);
  expect_refused(run(unknown), out, "unknown class 'forest'");
  expect_refused(run(unknown), out, "building, road, bare, grass, tree, water");
  // Labels outside the image (the same polygons moved 50 km east).
  const std::string outside = in + "/outside.geojson";
  ASSERT_EQ(run_shell("ogr2ogr -s_srs EPSG:32618 -t_srs EPSG:4326 -dialect SQLite -sql "
                      "\"SELECT class, ShiftCoords(ST_Transform(geometry, 32618), 50000, 0) AS geometry FROM labels\" " +
                      q(outside) + " " + q(kLabels)).exit_code, 0);
  expect_refused(run(outside), out, "no label falls inside the image grid");
  // Fewer than two classes.
  const std::string one = in + "/one.geojson";
  ASSERT_EQ(run_shell("ogr2ogr -where \"class='tree'\" " + q(one) + " " + q(kLabels)).exit_code, 0);
  expect_refused(run(one), out, "fewer than 2 classes");
  // A missing labels file is an input error.
  expect_refused(run(in + "/none.geojson"), out, "no such file", 3);
}

TEST(ClassifyCommand, ModelForThreeBandsIsRefusedOnOneBand) {
  const std::string dir = temp_dir("classify-bands");
  const std::string rgb = dir + "/rgb.tif", pan = dir + "/pan.tif", model = dir + "/rgb-model.yml";
  ASSERT_EQ(run_shell("gdal_translate -q -b 1 -b 2 -b 3 " + q(kImage) + " " + q(rgb)).exit_code, 0);
  ASSERT_EQ(run_shell("gdal_translate -q -b 1 -colorinterp gray " + q(kImage) + " " + q(pan)).exit_code, 0);
  // The fewer labels of the fixture: this test is about the band check, not the training.
  ASSERT_EQ(run_heatcover({"classify", rgb, "--labels", haiti().small_labels, "-o", dir + "/rgb-heat.tif", "--save-model", model}).exit_code, 0);
  const std::string out = temp_dir("classify-bands-out");
  expect_refused({"classify", pan, "--model", model, "-o", out + "/heat.tif"}, out,
                 "has 1 band (grey) but the model");
  expect_refused({"classify", kImage, "--model", model, "-o", out + "/heat.tif"}, out, "3 bands (R,G,B)");
}

TEST(ClassifyCommand, UsageErrors) {
  const std::string out = temp_dir("classify-usage");
  expect_refused({"classify", kImage, "-o", out + "/h.tif"}, out, "--labels", 2);
  expect_refused({"classify", kImage, "--labels", kLabels}, out, "-o HEAT.tif", 2);
  expect_refused({"classify", kImage, "--labels", kLabels, "-o", out + "/h.tif", "--profile", "volcano"}, out,
                 "volcano", 2);
}

TEST(ClassifyCommand, FloodProfileChangesHeatNotClasses) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-flood");
  const RunResult r = run_heatcover({"classify", kImage, "--model", t.model, "--profile", "flood", "-o", dir + "/h.tif"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> cls = band_values(dir + "/h.tif", 2), heat = band_values(dir + "/h.tif", 1);
  // Index 6 is `unknown` (unseen terrain), whose heat is --unknown-heat (0.8 by default).
  const std::map<int, double> flood = {{0, 1.0}, {1, 0.8}, {2, 0.7}, {3, 0.5}, {4, 0.4}, {5, 0.3}, {6, 0.8}};
  int checked = 0;
  for (size_t i = 0; i < cls.size(); ++i) {
    if (cls[i] < 0) continue;
    // Flood profile order: building, water, road, bare, grass, tree.
    EXPECT_NEAR(heat[i], flood.at(int(cls[i])), 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 3200);
}

TEST(ClassifyCommand, LandCoverRasterGivesExactHeats) {
  const std::string dir = temp_dir("classify-lc");
  // A 12 x 12 WorldCover-coded grid of 10 m pixels (3 x 3 cells of 40 m) as ASCII grid.
  std::string asc = "ncols 12\nnrows 12\nxllcorner 600000\nyllcorner 3999880\ncellsize 10\nNODATA_value 0\n";
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      const int r = y / 4, c = x / 4, i = (y % 4) * 4 + x % 4;
      int code = 80;
      if (r == 0 && c == 0) code = 50;
      if (r == 0 && c == 1) code = i < 10 ? 10 : 80;
      if (r == 1 && c == 1) code = i < 7 ? 0 : 60;
      asc += std::to_string(code) + (x == 11 ? "\n" : " ");
    }
  }
  write_text(dir + "/lc.asc", asc);
  ASSERT_EQ(run_shell("gdal_translate -q -a_srs EPSG:32633 -ot Byte " + q(dir + "/lc.asc") + " " + q(dir + "/lc.tif")).exit_code, 0);
  const RunResult r = run_heatcover({"classify", "--landcover", dir + "/lc.tif", "-o", dir + "/heat.tif", "--reduce",
                                     "mean", "--classes-out", dir + "/cells.gpkg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> heat = band_values(dir + "/heat.tif", 1);
  ASSERT_EQ(heat.size(), 9u);
  EXPECT_NEAR(heat[0], 1.0, 1e-7);
  EXPECT_NEAR(heat[1], (10 * 0.4 + 6 * 0.2) / 16, 1e-7);
  EXPECT_NEAR(heat[4], 0.6, 1e-7);
  EXPECT_NEAR(heat[8], 0.2, 1e-7);
  const RunResult o = run_shell("ogrinfo -ro -q " + q(dir + "/cells.gpkg") + " -sql \"SELECT class FROM classes WHERE row = 0 AND col = 1\"");
  EXPECT_NE(o.out.find("class (String) = tree"), std::string::npos) << o.out;
}

TEST(ClassifyCommand, CellsLayerGivesTheSameGrid) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-cells");
  // The classes-out GeoJSON (WGS84) is a cell layer like tile's: reuse it as --cells.
  ASSERT_EQ(run_heatcover({"classify", kImage, "--model", t.model, "--cells", t.cells, "-o", dir + "/a.tif"}).exit_code, 0);
  ASSERT_EQ(run_heatcover({"classify", kImage, "--model", t.model, "-o", dir + "/b.tif"}).exit_code, 0);
  EXPECT_EQ(checksums(dir + "/a.tif"), checksums(dir + "/b.tif"));
  const CPLJSONObject info = gdalinfo(dir + "/a.tif");
  EXPECT_DOUBLE_EQ(info.GetArray("geoTransform")[0].ToDouble(), 792988.0);
}

TEST(ClassifyCommand, ProbabilitiesHaveOneNamedBandPerClassAndSumToOne) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const CPLJSONArray bands = gdalinfo(t.probabilities).GetArray("bands");
  ASSERT_EQ(bands.Size(), 6);
  const std::vector<std::string> names = {"building", "road", "bare", "grass", "tree", "water"};
  for (int b = 0; b < 6; ++b) EXPECT_EQ(bands[b].GetString("description"), names[size_t(b)]);
  std::vector<std::vector<double>> p;
  for (int b = 1; b <= 6; ++b) p.push_back(band_values(t.probabilities, b));
  const std::vector<double> cls = band_values(t.heat, 2), conf = band_values(t.heat, 3), labelled = labelled_flags(t.cells);
  ASSERT_EQ(p[0].size(), cls.size());
  ASSERT_EQ(labelled.size(), cls.size());
  int checked = 0;
  for (size_t i = 0; i < cls.size(); ++i) {
    if (cls[i] < 0) continue;
    double sum = 0, best = -1;
    int arg = -1;
    for (int k = 0; k < 6; ++k) {
      sum += p[size_t(k)][i];
      if (p[size_t(k)][i] > best) best = p[size_t(k)][i], arg = k;
    }
    EXPECT_NEAR(sum, 1.0, 1e-4);
    // Predicted cells: the class band is the most probable class (or unknown), the
    // confidence band its probability.
    if (labelled[i] == 0 && cls[i] != 6) {
      EXPECT_EQ(int(cls[i]), arg);
      EXPECT_NEAR(conf[i], best, 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
}

TEST(ClassifyCommand, ReportLeadsWithRegionFoldsAndCarriesCalibrationAndUnknown) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string text = read_file(t.report);
  // What matters first: summary, warnings and region-fold scores before the cell-wise CV.
  const size_t summary = text.find("\"summary\""), region = text.find("\"region_folds\""),
               cell = text.find("\"cross_validation\"");
  ASSERT_NE(region, std::string::npos);
  ASSERT_NE(cell, std::string::npos);
  EXPECT_LT(summary, region);
  EXPECT_LT(region, cell);
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(text));
  const CPLJSONObject root = doc.GetRoot();
  // The sample labels water in one place only (the pond): the one warning says so.
  const CPLJSONArray warnings = root.GetArray("warnings");
  ASSERT_EQ(warnings.Size(), 1);
  EXPECT_NE(warnings[0].ToString().find("'water' is labelled in one region only"), std::string::npos)
      << warnings[0].ToString();
  EXPECT_NE(t.err.find("classify: warning: 'water' is labelled in one region only"), std::string::npos) << t.err;
  const double acc = root.GetDouble("region_folds/accuracy");
  EXPECT_GT(acc, 0.5);
  EXPECT_LT(acc, root.GetDouble("cross_validation/accuracy"));  // a held-out region is harder
  const CPLJSONArray bins = root.GetArray("calibration/reliability");
  ASSERT_EQ(bins.Size(), 10);
  int cells = 0;
  for (int b = 0; b < bins.Size(); ++b) cells += bins[b].GetInteger("cells");
  EXPECT_EQ(cells, root.GetInteger("grid/labelled_cells"));
  EXPECT_GT(root.GetDouble("calibration/ece"), 0.0);
  EXPECT_LT(root.GetDouble("calibration/ece"), 0.2);
  EXPECT_GE(root.GetInteger("unknown/cells"), 0);
  EXPECT_DOUBLE_EQ(root.GetDouble("unknown/heat"), 0.8);
  // Per-class precision and recall come from the region folds.
  const CPLJSONArray classes = root.GetArray("classes");
  const CPLJSONArray matrix = root.GetArray("region_folds/confusion_matrix/matrix");
  int row0 = 0;
  for (int j = 0; j < matrix[0].ToArray().Size(); ++j) row0 += matrix[0].ToArray()[j].ToInteger();
  EXPECT_NEAR(classes[0].GetDouble("recall"), double(matrix[0].ToArray()[0].ToInteger()) / row0, 1e-9);
}

TEST(ClassifyCommand, SuggestionsAreSpreadUnlabelledCellsWithAnEmptyClass) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const RunResult r = run_shell("ogrinfo -ro -q " + q(t.todo) + " suggestions");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int features = 0, null_class = 0;
  std::vector<std::pair<int, int>> rc;
  std::vector<std::string> reasons;
  int row = -1;
  while (std::getline(in, line)) {
    features += line.rfind("OGRFeature(", 0) == 0;
    null_class += line.find("class (String) = (null)") != std::string::npos;
    if (line.find("  reason (String) = ") == 0) reasons.push_back(line.substr(20));
    if (line.find("  row (Integer) = ") == 0) row = std::stoi(line.substr(18));
    if (line.find("  col (Integer) = ") == 0) rc.push_back({row, std::stoi(line.substr(18))});
  }
  EXPECT_EQ(features, 30);
  EXPECT_EQ(null_class, 30);
  ASSERT_EQ(rc.size(), 30u);
  // Water is labelled in one place (the pond): a tenth of the suggestions look for a second
  // place of it first, then the unknown cells, then the least confident.
  ASSERT_EQ(reasons.size(), 30u);
  for (size_t k = 0; k < 3; ++k)
    EXPECT_EQ(reasons[k].rfind("likeliest 'water' away from its one labelled region (p = 0.", 0), 0u) << reasons[k];
  EXPECT_EQ(reasons[3], "unknown terrain");
  EXPECT_EQ(reasons.back(), "least confident");
  // ... and not beside the pond (rows 37-38, cols 59-60).
  for (size_t k = 0; k < 3; ++k)
    EXPECT_TRUE(rc[k].first < 35 || rc[k].first > 40 || rc[k].second < 57 || rc[k].second > 62)
        << rc[k].first << " " << rc[k].second;
  // Not N neighbours of one patch: no two suggestions share a cell or touch.
  for (size_t a = 0; a < rc.size(); ++a)
    for (size_t b = a + 1; b < rc.size(); ++b)
      EXPECT_GT(std::max(std::abs(rc[a].first - rc[b].first), std::abs(rc[a].second - rc[b].second)), 1);
  // In the labels' CRS (WGS84 for labels.geojson).
  const RunResult srs = run_shell("ogrinfo -ro -so -al " + q(t.todo) + " | grep -c 'WGS 84'");
  EXPECT_EQ(srs.exit_code, 0) << srs.out;
}

TEST(ClassifyCommand, AFilledSuggestionLayerWithItsQgisStyleComesBackAsLabels) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-todo-back");
  const std::string todo = dir + "/todo.gpkg";
  std::filesystem::copy_file(t.todo, todo);
  // The CLI styled it for QGIS: the suggestions layer first, then layer_styles.
  const RunResult layers = run_shell("ogrinfo -ro -q " + q(todo));
  ASSERT_EQ(layers.exit_code, 0) << layers.err;
  EXPECT_NE(layers.out.find("1: suggestions (Polygon)"), std::string::npos) << layers.out;
  EXPECT_NE(layers.out.find("layer_styles"), std::string::npos) << layers.out;
  // The analyst fills three cells (in QGIS; here with SQL through ogrinfo).
  const RunResult fill = run_shell("ogrinfo -q " + q(todo) + " -dialect SQLite -sql " +
                                   q("UPDATE suggestions SET class = 'tree' WHERE priority <= 3"));
  ASSERT_EQ(fill.exit_code, 0) << fill.err;
  const RunResult r = run_heatcover({"classify", kImage, "--labels", kLabels, "--labels", todo, "-o",
                                     dir + "/heat.tif", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument before, after;
  ASSERT_TRUE(before.Load(t.report));
  ASSERT_TRUE(after.Load(dir + "/report.json"));
  EXPECT_EQ(after.GetRoot().GetInteger("grid/labelled_cells"), before.GetRoot().GetInteger("grid/labelled_cells") + 3)
      << r.err;
}

TEST(ClassifyCommand, TrustOptionsAreChecked) {
  const std::string dir = temp_dir("classify-trust-bad");
  expect_refused({"classify", kImage, "--labels", kLabels, "-o", dir + "/h.tif", "--heat-from", "mean"}, dir,
                 "--heat-from", 2);
  expect_refused({"classify", kImage, "--labels", kLabels, "-o", dir + "/h.tif", "--unknown-heat", "1.5"}, dir,
                 "--unknown-heat", 2);
  expect_refused({"classify", kImage, "--labels", kLabels, "-o", dir + "/h.tif", "--suggest", "5"}, dir,
                 "--suggest-out", 2);
  expect_refused({"classify", kImage, "--labels", kLabels, "-o", dir + "/h.tif", "--suggest", "5", "--suggest-out",
                  dir + "/t.txt"}, dir, "t.txt", 2);
  expect_refused({"classify", "--landcover", kImage, "-o", dir + "/h.tif", "--probabilities", dir + "/p.tif"}, dir,
                 "--probabilities", 2);
  expect_refused({"classify", kImage, "--labels", kLabels, "--labels", dir + "/none.gpkg", "-o", dir + "/h.tif"}, dir,
                 "none.gpkg", 3);
}

// An OSM-style layer over the Haiti sample: no class field, tags instead (building=yes
// polygons, highway=residential lines through the road cells, natural/landuse areas, and
// building=no over the tree areas, which the map ignores). Through --class-map it labels
// exactly the cells labels.geojson labels, so the heat raster is the fixture's.
TEST(ClassifyCommand, ClassMapTurnsOsmTagsIntoLabels) {
  const Trained& t = trained();
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string dir = temp_dir("classify-class-map");
  const std::string osm = dir + "/osm.geojson";
  ASSERT_EQ(run_shell("ogr2ogr -dialect SQLite -sql \""
                      "SELECT CASE WHEN class='building' THEN 'yes' END AS building, "
                      "CASE WHEN class='road' THEN 'residential' END AS highway, "
                      "CASE WHEN class='water' THEN 'water' WHEN class='bare' THEN 'sand' END AS 'natural', "
                      "CASE WHEN class='tree' THEN 'forest' WHEN class='grass' THEN 'farmland' END AS landuse, "
                      "CASE WHEN class='road' THEN MakeLine(geometry, ShiftCoords(geometry, 0.00001, 0)) "
                      "ELSE geometry END AS geometry FROM labels "
                      "UNION ALL SELECT 'no', NULL, NULL, NULL, geometry FROM labels WHERE class='tree'\" " +
                      q(osm) + " " + q(kLabels)).exit_code, 0);
  const RunResult info = run_shell("ogrinfo -al -so " + q(osm) + " | grep -E 'Geometry|Feature Count|highway'");
  EXPECT_NE(info.out.find("highway: String"), std::string::npos) << info.out;
  EXPECT_EQ(info.out.find("class:"), std::string::npos) << info.out;
  // One line per road point of the labels (counted from the labels, not written here).
  const RunResult road_points = run_shell("ogrinfo -al " + q(kLabels) + " | grep -c 'class (String) = road'");
  ASSERT_EQ(road_points.exit_code, 0) << road_points.err;
  EXPECT_GT(std::stoi(road_points.out), 0);
  EXPECT_EQ(run_shell("ogrinfo -al " + q(osm) + " | grep -c LINESTRING").out, road_points.out);
  const std::string map = write_text(dir + "/osm.csv",
                                     "field,value,class\n"
                                     "building,no,-\n"
                                     "building,*,building\n"
                                     "highway,footway,-\n"
                                     "highway,*,road\n"
                                     "natural,water,water\n"
                                     "natural,sand,bare\n"
                                     "landuse,forest,tree\n"
                                     "landuse,farmland,grass\n");
  const RunResult r = run_heatcover({"classify", kImage, "--labels", osm, "--class-map", map, "-o", dir + "/heat.tif"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // As many labelled cells as the fixture's training on labels.geojson itself.
  CPLJSONDocument report;
  ASSERT_TRUE(report.Load(t.report));
  const int labelled = report.GetRoot().GetInteger("grid/labelled_cells");
  EXPECT_GT(labelled, 0);
  EXPECT_NE(r.err.find(std::to_string(labelled) + " labelled in 6 classes"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("match no class of class map"), std::string::npos) << r.err;  // the building=no areas
  EXPECT_EQ(checksums(dir + "/heat.tif"), checksums(t.heat));

  // Bad maps: one line naming the map and the line, exit 4, nothing written.
  const std::string out = temp_dir("classify-class-map-out");
  const std::string bad = write_text(dir + "/bad.csv", "field,value,class\nbuilding,*,building\nnatural,water,lake\n");
  expect_refused({"classify", kImage, "--labels", osm, "--class-map", bad, "-o", out + "/heat.tif"}, out,
                 "bad.csv: line 3: unknown class 'lake'");
  const std::string noheader = write_text(dir + "/noheader.csv", "building,*,building\n");
  expect_refused({"classify", kImage, "--labels", osm, "--class-map", noheader, "-o", out + "/heat.tif"}, out,
                 "noheader.csv: line 1: the class map must start with the header 'field,value,class'");
  const std::string nofield = write_text(dir + "/nofield.csv", "field,value,class\nfclass,*,road\n");
  expect_refused({"classify", kImage, "--labels", osm, "--class-map", nofield, "-o", out + "/heat.tif"}, out,
                 "none of the class map's fields (fclass) is in the layer");
  expect_refused({"classify", kImage, "--labels", osm, "--class-map", dir + "/none.csv", "-o", out + "/heat.tif"},
                 out, "cannot open the class map", 3);
  expect_refused({"classify", kImage, "--labels", osm, "--class-map", map, "--class-field", "kind", "-o",
                  out + "/heat.tif"},
                 out, "--class-map and --class-field exclude each other", 2);
}

// --before and --footprints refuse bad input with one line, exit 4, nothing written.
TEST(ClassifyCommand, BadBeforeAndFootprintsAreOneLine) {
  const std::string out = temp_dir("classify-damage-bad");
  const std::string samples = HEATCOVER_SAMPLES;
  const std::string footprints = samples + "/atlanta_sn4/footprints.geojson";
  // Haiti's 4 bands against Atlanta's 3.
  expect_refused({"classify", kImage, "--labels", kLabels, "--before", samples + "/atlanta_sn4/rgb.tif", "-o",
                  out + "/h.tif", "--report", out + "/r.json"},
                 out, "--before needs the same bands");
  // Footprints without the class field ('class' by default).
  expect_refused({"classify", samples + "/atlanta_sn4/rgb.tif", "--labels", footprints, "--footprints", "--profile",
                  "damage", "-o", out + "/h.tif"},
                 out, "field 'class' not found");
  expect_refused({"classify", samples + "/atlanta_sn4/rgb.tif", "--labels", footprints, "--class-map",
                  samples + "/damage/building_map.csv", "--open-class", "meadow", "--profile", "damage", "-o",
                  out + "/h.tif"},
                 out, "--open-class 'meadow'");
  expect_refused({"classify", kImage, "--footprints", "--model", "m.yml", "-o", out + "/h.tif"}, out,
                 "need --labels FOOTPRINTS", 2);
}
