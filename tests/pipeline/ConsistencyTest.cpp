// The documentation (README.md and the pages of docs/), the help texts and the tool agree:
// each test runs what a newcomer would (an example, a documented key, a documented file or
// layer name) and checks the tool does what the page that says it says. On the bundled Haiti sample with its trained model
// (support/HaitiFixture.hpp) and small synthetic inputs.
#include <cpl_json.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/Version.hpp"
#include "support/Exports.hpp"
#include "export/Palette.hpp"
#include "geo/Gdal.hpp"
#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
namespace fs = std::filesystem;

namespace {

const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kLaunch = std::string(HEATCOVER_SAMPLES) + "/haiti/launch.geojson";

std::string readme() { return test::read_file(std::string(HEATCOVER_SOURCE_DIR) + "/README.md"); }

// A page of the manual, docs/<name>.md.
std::string page(const std::string& name) {
  return test::read_file(std::string(HEATCOVER_SOURCE_DIR) + "/docs/" + name + ".md");
}

// README.md and every page of docs/, one after the other (for what no page may say).
std::string all_docs() {
  std::string text = readme();
  for (const auto& e : fs::directory_iterator(std::string(HEATCOVER_SOURCE_DIR) + "/docs"))
    if (e.path().extension() == ".md") text += test::read_file(e.path().string());
  return text;
}

std::string q(const std::string& s) { return test::shell_quote(s); }

// The line of `text` that starts with `prefix` (inside a code block), whitespace-split.
std::vector<std::string> doc_command(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) {
      const auto hash = line.find(" #");
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream words(line);
      std::vector<std::string> out;
      for (std::string w; words >> w;) out.push_back(w);
      return out;
    }
  return {};
}

CPLJSONObject load_json(const std::string& path) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path)) << path;
  return doc.GetRoot();
}

// Cells with no data in band 1 of a heat raster.
int nodata_cells(const std::string& path) {
  geo::init_gdal();
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) return -1;
  GDALRasterBand* b = ds->GetRasterBand(1);
  int has = 0;
  const double nd = b->GetNoDataValue(&has);
  std::vector<float> v(size_t(ds->GetRasterXSize()) * ds->GetRasterYSize());
  const CPLErr err = b->RasterIO(GF_Read, 0, 0, ds->GetRasterXSize(), ds->GetRasterYSize(), v.data(),
                                 ds->GetRasterXSize(), ds->GetRasterYSize(), GDT_Float32, 0, 0);
  if (err != CE_None || !has) return -1;
  return int(std::count(v.begin(), v.end(), float(nd)));
}

// The Haiti sample with its top-left 120 x 120 pixels (600 m, 15 x 15 cells) set to 0 in
// every band: an untagged black fill like the Manila scene's wedge.
std::string black_corner_copy(const std::string& dir) {
  geo::init_gdal();
  const std::string path = dir + "/black-corner.tif";
  const geo::DatasetPtr src(GDALDataset::Open(kImage.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  EXPECT_NE(src, nullptr);
  if (!src) return path;
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  const geo::DatasetPtr dst(gtiff->CreateCopy(path.c_str(), src.get(), FALSE, nullptr, nullptr, nullptr));
  EXPECT_NE(dst, nullptr);
  if (!dst) return path;
  std::vector<double> zeros(120 * 120, 0.0);
  for (int b = 1; b <= dst->GetRasterCount(); ++b) {
    dst->GetRasterBand(b)->DeleteNoDataValue();
    EXPECT_EQ(dst->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, 120, 120, zeros.data(), 120, 120, GDT_Float64, 0, 0),
              CE_None);
  }
  return path;
}

}  // namespace

// 1. The plan page's example (docs/plan.md): its launch point lies inside the bundled scene.
TEST(ReadmeAgrees, PlanExampleRunsOnTheSample) {
  std::vector<std::string> cmd = doc_command(page("plan"), "heatcover plan heat.tif -o routes.geojson --uavs");
  ASSERT_GT(cmd.size(), 3u) << "docs/plan.md has no `heatcover plan heat.tif -o routes.geojson --uavs` example";
  const std::string dir = test::temp_dir("readme-plan");
  std::vector<std::string> args(cmd.begin() + 1, cmd.end());
  for (auto& a : args) {
    if (a == "heat.tif") a = test::haiti().heat;
    if (a == "routes.geojson") a = dir + "/routes.geojson";
  }
  args.insert(args.end(), {"--iterations", "100", "-q"});  // bounded work; the example's options as written
  const auto r = test::run_heatcover(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(dir + "/routes.geojson"));
}

// 2. The render page (docs/render.md) names the colours of export/Palette.hpp.
TEST(ReadmeAgrees, HeatColoursAreThePalettes) {
  const out::Rgb low = out::heat_colour(0), high = out::heat_colour(1);
  EXPECT_EQ(low.r, 255);  // pale yellow
  EXPECT_EQ(low.g, 255);
  EXPECT_EQ(low.b, 204);
  EXPECT_EQ(high.r, 128);  // dark red
  EXPECT_EQ(high.g, 0);
  const std::string text = page("render");
  EXPECT_NE(text.find("pale yellow 0 = nobody"), std::string::npos);
  EXPECT_NE(text.find("dark red 1 = people in danger"), std::string::npos);
  EXPECT_EQ(all_docs().find("dark blue 0"), std::string::npos);
}

// 4. --cv-block: the help's default and its meaning.
TEST(ReadmeAgrees, CvBlockHelpSaysWhatZeroMeans) {
  const auto r = test::run_heatcover({"classify", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.out.find("--cv-block");
  ASSERT_NE(at, std::string::npos) << r.out;
  // One entry of the help, its wrapped lines joined.
  const std::string entry =
      std::regex_replace(r.out.substr(at, r.out.find("\n  -", at + 1) - at), std::regex("\\s+"), " ");
  EXPECT_NE(entry.find("(=0)"), std::string::npos) << entry;
  EXPECT_NE(entry.find("0 = whole labelled regions"), std::string::npos) << entry;
  EXPECT_EQ(entry.find("0 = single cells"), std::string::npos) << entry;
}

// 5. missions --show: the members docs/missions.md names.
TEST(ReadmeAgrees, MissionsShowHasTheDocumentedMembers) {
  const std::string dir = test::write_sample_inputs(test::temp_dir("readme-missions"), 2);
  const std::string record = dir + "/mission.gpkg";
  ASSERT_EQ(test::run_heatcover({"missions", record, "--add", dir + "/routes.geojson", "-q"}).exit_code, 0);
  const auto r = test::run_heatcover({"missions", record, "--show", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(r.out));
  const CPLJSONObject root = doc.GetRoot();
  // The mission row's columns at the top level, as docs/missions.md says; no `mission` key.
  EXPECT_EQ(root.GetInteger("id"), 1);
  EXPECT_FALSE(root.GetString("created_utc").empty());
  EXPECT_FALSE(root.GetObj("mission").IsValid());
  EXPECT_EQ(root.GetObj("command_line").GetType(), CPLJSONObject::Type::Array);
  EXPECT_TRUE(root.GetObj("inputs").IsValid());
  EXPECT_TRUE(root.GetObj("uavs").IsValid());
  const std::string text = page("missions");
  EXPECT_NE(text.find("the columns of the mission's row of the `mission` table as its\ntop-level members"),
            std::string::npos);
}

// 6. export's ground-station file names: what it writes is what its help says.
TEST(ReadmeAgrees, ExportPlanNamesAreTheHelps) {
  const std::string dir = test::write_sample_inputs(test::temp_dir("readme-export"), 2);
  fs::create_directories(dir + "/out");
  const auto r = test::run_heatcover({"export", dir + "/routes.geojson", "-o", dir + "/out/mission.plan", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::list_dir(dir + "/out"), (std::vector<std::string>{"mission-uav1.plan", "mission-uav2.plan"}));
  const auto help = test::run_heatcover({"export", "--help"});
  EXPECT_NE(help.out.find("-o mission.plan writes mission-uav1.plan, mission-uav2.plan"), std::string::npos)
      << help.out;
  EXPECT_EQ(help.out.find("OUT-uav<K>"), std::string::npos) << help.out;
  EXPECT_NE(page("export").find("mission-uav1.plan, mission-uav2.plan"), std::string::npos);
  const auto run_help = test::run_heatcover({"run", "--help"});
  EXPECT_NE(run_help.out.find("uav<K>-<site>.plan"), std::string::npos) << run_help.out;
}

// 8. -t_srs with a large scale error (Web Mercator at 18.5 N) is obeyed with a warning.
TEST(ReadmeAgrees, WebMercatorGridWarnsWithItsScaleError) {
  const auto r = test::run_heatcover({"info", kImage, "-t_srs", "EPSG:3857"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex warning("info: warning: -t_srs EPSG:3857 has a scale error of ([0-9.]+)% at the image centre");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, warning)) << r.err;
  // The larger of the two axes: north-south, 1 / cos(18.51 deg) x a / M(18.51 deg) - 1 on WGS 84
  // (the east-west error is 5.45%).
  EXPECT_NEAR(std::stod(m[1]), 6.06, 0.05);
  // docs/cell-grid.md quotes the same figure.
  EXPECT_NE(page("cell-grid").find("-t_srs EPSG:3857 has a scale error of " + std::string(m[1]) + "%"), std::string::npos);
  // The UTM zone of the sample: no warning.
  const auto utm = test::run_heatcover({"info", kImage, "-t_srs", "EPSG:32618"});
  ASSERT_EQ(utm.exit_code, 0) << utm.err;
  EXPECT_EQ(utm.err.find("scale error"), std::string::npos) << utm.err;
}

// 7. --src-nodata on classify and run, as on tile: a black corner becomes no-data.
TEST(SrcNodata, ClassifyAndRunTakeItAsTileDoes) {
  const std::string dir = test::temp_dir("src-nodata");
  const std::string image = black_corner_copy(dir);
  const std::string model = test::haiti().model;
  auto plain = test::run_heatcover({"classify", image, "--model", model, "-o", dir + "/plain.tif", "-q"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  auto masked = test::run_heatcover(
      {"classify", image, "--model", model, "--src-nodata", "0", "-o", dir + "/masked.tif", "-q"});
  ASSERT_EQ(masked.exit_code, 0) << masked.err;
  const int before = nodata_cells(dir + "/plain.tif"), after = nodata_cells(dir + "/masked.tif");
  ASSERT_GE(before, 0);
  // 15 x 15 cells are entirely black (the 16th row and column are partly inside).
  EXPECT_GE(after - before, 15 * 15) << before << " -> " << after;
  EXPECT_LE(after - before, 16 * 16) << before << " -> " << after;

  // run: the same heat, and tile's cells.gpkg agrees (valid_fraction 0 in the corner).
  const std::string out = dir + "/mission";
  auto run = test::run_heatcover({"run", image, "--model", model, "--src-nodata", "0", "--launch-file", kLaunch,
                                  "--endurance", "8km", "--iterations", "100", "-q", "-o", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nodata_cells(out + "/heat.tif"), after);
  auto corner = test::run_shell("sqlite3 " + q(out + "/cells.gpkg") +
                                " \"SELECT COUNT(*) FROM cells WHERE \\\"row\\\" < 15 AND col < 15 AND valid_fraction = 0\"");
  EXPECT_EQ(corner.exit_code, 0) << corner.err;
  EXPECT_EQ(corner.out, "225\n") << corner.err;

  // 9. Layer names: cells.gpkg has `cells`, classes.gpkg `classes` (and its QGIS styles).
  auto cells = test::run_shell("ogrinfo -ro -q " + q(out + "/cells.gpkg"));
  EXPECT_NE(cells.out.find("1: cells"), std::string::npos) << cells.out;
  auto classes = test::run_shell("ogrinfo -ro -q " + q(out + "/classes.gpkg"));
  EXPECT_NE(classes.out.find("1: classes"), std::string::npos) << classes.out;
  EXPECT_EQ(classes.out.find("cells"), std::string::npos) << classes.out;
  auto styles = test::run_shell("sqlite3 " + q(out + "/classes.gpkg") +
                                " \"SELECT DISTINCT f_table_name FROM layer_styles\"");
  EXPECT_EQ(styles.out, "classes\n") << styles.err;

  // 3. The keys of run's report.json that docs/run.md gives (no labels here: plan totals only).
  const CPLJSONObject report = load_json(out + "/report.json");
  EXPECT_GT(report.GetDouble("plan/total_reward"), 0);
  EXPECT_FALSE(report.GetObj("classify").IsValid());
  EXPECT_NE(page("run").find("`jq .plan.total_reward report.json`"), std::string::npos);
}

// Bad values of the new option: usage errors, nothing written.
TEST(SrcNodata, BadValueIsAUsageError) {
  const std::string dir = test::temp_dir("src-nodata-bad");
  auto c = test::run_heatcover({"classify", kImage, "--model", test::haiti().model, "--src-nodata", "black", "-o",
                                dir + "/heat.tif"});
  EXPECT_EQ(c.exit_code, 2) << c.err;
  EXPECT_EQ(c.err.rfind("ERROR: classify: ", 0), 0u) << c.err;
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
  auto r = test::run_heatcover({"run", kImage, "--model", test::haiti().model, "--src-nodata", "1e999x", "--endurance",
                                "8km", "-o", dir + "/mission"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("ERROR: run: ", 0), 0u) << r.err;
  EXPECT_TRUE(test::list_dir(dir).empty());
}

// 3. run trained on labels: the classify report sits under `classify`, as docs/run.md says.
TEST(ReadmeAgrees, RunReportHoldsTheClassifySummaryWhereTheReadmeSays) {
  const std::string out = test::temp_dir("run-report") + "/mission";
  auto r = test::run_heatcover({"run", kImage, "--labels", test::haiti().small_labels, "--launch-file", kLaunch,
                                "--endurance", "8km", "--iterations", "100", "-q", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CPLJSONObject report = load_json(out + "/report.json");
  EXPECT_FALSE(report.GetString("classify/summary").empty());
  EXPECT_GT(report.GetDouble("plan/total_reward"), 0);
  EXPECT_NE(page("run").find("(`jq .classify.summary report.json`)"), std::string::npos);
  // The heatcover that wrote it, once at the top (docs/install.md "Versions"), as in the
  // classify report of the fixture.
  EXPECT_EQ(report.GetString("heatcover_version"), version_string());
  EXPECT_FALSE(report.GetObj("classify/heatcover_version").IsValid());
  EXPECT_EQ(load_json(test::haiti().report).GetString("heatcover_version"), version_string());
}

// 10. run has no -of to honour: refused before any work, nothing written.
TEST(RunOptions, OutputFormatIsRefused) {
  const std::string base = test::temp_dir("run-of");
  auto r = test::run_heatcover({"run", kImage, "--model", test::haiti().model, "--endurance", "8km", "-of", "GTiff",
                                "-o", base + "/mission"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("ERROR: run: -of 'GTiff'", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(test::list_dir(base).empty());
}

// 10b. run's -co reaches the GeoTIFF driver of heat.tif, as classify's does (never dropped;
// the default is DEFLATE).
TEST(RunOptions, CreationOptionsReachTheHeatRaster) {
  const std::string out = test::temp_dir("run-co") + "/mission";
  auto r = test::run_heatcover({"run", kImage, "--model", test::haiti().model, "--endurance", "8km", "--iterations",
                                "50", "-co", "COMPRESS=LZW", "-q", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = test::run_shell("gdalinfo -json " + q(out + "/heat.tif"));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(info.out));
  EXPECT_EQ(doc.GetRoot().GetString("metadata/IMAGE_STRUCTURE/COMPRESSION"), "LZW") << info.out;
}

// 11. Every CMake option of the project is read somewhere (HEATCOVER_BUILD_BENCH was not).
TEST(BuildOptions, EveryOptionIsUsed) {
  std::string cmake;
  for (auto it = fs::recursive_directory_iterator(HEATCOVER_SOURCE_DIR); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (it->is_directory() && (name == "build" || name == ".git" || name == "data")) {
      it.disable_recursion_pending();
      continue;
    }
    if (name == "CMakeLists.txt" || p.extension() == ".cmake") cmake += test::read_file(p.string());
  }
  const std::regex option(R"(option\((HEATCOVER_[A-Z_]+))");
  int options = 0;
  for (std::sregex_iterator it(cmake.begin(), cmake.end(), option), end; it != end; ++it) {
    ++options;
    const std::string name = (*it)[1];
    size_t uses = 0;
    for (size_t at = cmake.find(name); at != std::string::npos; at = cmake.find(name, at + 1)) ++uses;
    EXPECT_GE(uses, 2u) << name << " is declared but never read";
  }
  EXPECT_GE(options, 3);
  EXPECT_EQ(all_docs().find("HEATCOVER_BUILD_BENCH"), std::string::npos);
}

// 12. BENCHMARKS.md names the sample's grid rows x cols, as the tool prints it.
TEST(BenchmarksAgree, HaitiGridIsRowsByCols) {
  const auto r = test::run_heatcover({"info", kImage});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(r.out));
  const int rows = doc.GetRoot().GetInteger("grid/rows"), cols = doc.GetRoot().GetInteger("grid/cols");
  ASSERT_NE(rows, cols);
  const std::string bench = test::read_file(std::string(HEATCOVER_SOURCE_DIR) + "/BENCHMARKS.md");
  const std::string right = std::to_string(rows) + " x " + std::to_string(cols) + " cells";
  const std::string wrong = std::to_string(cols) + " x " + std::to_string(rows) + " cells";
  EXPECT_NE(bench.find(right), std::string::npos) << right;
  EXPECT_EQ(bench.find(wrong), std::string::npos) << wrong;
}

namespace {
// The long option names of a --help table (the option column of each entry).
std::vector<std::string> help_options(const std::string& help) {
  std::vector<std::string> names;
  const std::regex entry(R"(^  (?:-[A-Za-z] \[ )?--([A-Za-z0-9_-]+))");
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, entry)) names.push_back(m[1]);
  }
  return names;
}
}  // namespace

// 13. run takes the union of its stages' options: every option of tile, classify, plan and
// export is in run --help, except the per-stage inputs and outputs run names itself (DIR's
// files), export's --uav (DIR holds every UAV) and --formats (a listing); those are refused
// as unknown options.
TEST(RunOptions, HelpListsEveryOptionOfEveryStage) {
  const auto run = test::run_heatcover({"run", "--help"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> in_run = help_options(run.out);
  ASSERT_GT(in_run.size(), 60u) << run.out;
  const std::vector<std::pair<std::string, std::vector<std::string>>> stages = {
      {"tile", {"image", "output"}},
      {"classify",
       {"image", "output", "save-model", "report", "suggest", "suggest-out", "probabilities", "classes-out", "cells",
        "profiles"}},
      {"plan", {"input", "output", "algorithms"}},
      {"export", {"routes", "output", "uav", "heat", "formats"}},
  };
  for (const auto& [stage, excluded] : stages) {
    const auto help = test::run_heatcover({stage, "--help"});
    ASSERT_EQ(help.exit_code, 0) << help.err;
    const auto names = help_options(help.out);
    ASSERT_GT(names.size(), 5u) << help.out;
    for (const auto& name : names) {
      if (std::find(excluded.begin(), excluded.end(), name) != excluded.end()) continue;
      EXPECT_NE(std::find(in_run.begin(), in_run.end(), name), in_run.end())
          << stage << " --" << name << " is not in run --help";
    }
    // The excluded ones are refused by run (exit 2), not silently dropped.
    for (const auto& name : excluded) {
      if (name == "image" || name == "output") continue;  // run's own IMAGE and -o DIR
      EXPECT_EQ(std::find(in_run.begin(), in_run.end(), name), in_run.end()) << name;
      const auto r = test::run_heatcover({"run", kImage, "--" + name, "x", "-o", "/nonexistent/dir"});
      EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
      EXPECT_NE(r.err.find("--" + name), std::string::npos) << r.err;
    }
  }
}

// 14. Every option name shared by commands is declared once (pipeline/StageOptions.hpp):
// the option declarations of pipeline/*.cpp name each option once, but for each command's
// own input and output files, and --json: missions' switch plus bench top's hidden old name of -o.
TEST(OptionDeclarations, EverySharedOptionIsDeclaredOnce) {
  const std::regex declaration(R"re(\("([a-z][a-z0-9_-]*)(?:,[a-z])?",\s*(?:po::|new |value,))re");
  std::map<std::string, int> count;
  int files = 0;
  for (const auto& e : fs::directory_iterator(std::string(HEATCOVER_SOURCE_DIR) + "/pipeline")) {
    if (e.path().extension() != ".cpp") continue;
    ++files;
    const std::string text = test::read_file(e.path().string());
    for (std::sregex_iterator it(text.begin(), text.end(), declaration), end; it != end; ++it) ++count[(*it)[1]];
  }
  ASSERT_GT(files, 20);
  const std::vector<std::string> own = {"image", "output", "input", "routes", "heat", "json"};
  EXPECT_GT(count["firmware"], 0);
  for (const auto& [name, n] : count) {
    if (std::find(own.begin(), own.end(), name) != own.end()) continue;
    EXPECT_EQ(n, 1) << "--" << name << " is declared " << n << " times in pipeline/";
  }
}

// 15. One meaning per name: --record appends (plan, run); missions takes RECORD positionally.
TEST(OptionDeclarations, RecordAlwaysMeansAppend) {
  const auto missions = test::run_heatcover({"missions", "--help"});
  ASSERT_EQ(missions.exit_code, 0);
  const auto names = help_options(missions.out);
  EXPECT_EQ(std::find(names.begin(), names.end(), "record"), names.end()) << missions.out;
  EXPECT_EQ(missions.out.rfind("Usage: heatcover missions RECORD", 0), 0u) << missions.out;
  for (const char* command : {"plan", "run"}) {
    const auto help = test::run_heatcover({command, "--help"});
    const auto at = help.out.find("--record");
    ASSERT_NE(at, std::string::npos) << command;
    EXPECT_NE(help.out.find("append", at), std::string::npos) << command;
  }
}

// 16. The README's command table: one row per command, its input written positionally,
// linked to the command's page, which exists.
TEST(ReadmeAgrees, CommandTableNamesEveryCommand) {
  const std::string text = readme();
  const auto table = text.find("| command | input (positional) | output | what it does |");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = text.substr(table, text.find("\n\n", table) - table);
  for (const std::string c : {"info", "tile", "classify", "plan", "export", "render", "run", "missions", "bench"}) {
    EXPECT_NE(rows.find("| [`" + c + "`](docs/" + c + ".md) |"), std::string::npos) << c;
    EXPECT_TRUE(test::file_exists(std::string(HEATCOVER_SOURCE_DIR) + "/docs/" + c + ".md")) << c;
  }
  EXPECT_EQ(all_docs().find("missions --record"), std::string::npos);
}
