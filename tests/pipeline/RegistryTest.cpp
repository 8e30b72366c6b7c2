// The registries seen from outside: run's outputs table (pipeline/RunOutputs.hpp) is
// consistent with the export formats, and every list a user reads (plan --help, bench
// helps, export --help and --formats, run --help, the pages of docs/, the QGIS plugin's choices)
// names exactly what is registered.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include "core/Error.hpp"
#include "support/Exports.hpp"
#include "export/FormatRegistry.hpp"
#include "pipeline/RunOutputs.hpp"
#include "plan/PlannerRegistry.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::pipeline;

namespace {

// A page of the manual, docs/<name>.md.
std::string page(const std::string& name) {
  return test::read_file(std::string(HEATCOVER_SOURCE_DIR) + "/docs/" + name + ".md");
}

// The page from the heading `title` to the next heading of the same or a higher level.
std::string doc_section(const std::string& name, const std::string& title) {
  const std::string text = page(name);
  const size_t start = text.find("\n" + title + "\n");
  if (start == std::string::npos) return "";
  const size_t level = title.find(' ');
  const std::string next = "\n" + title.substr(0, level) + " ";
  size_t end = text.find(next, start + title.size() + 1);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

std::string doc_line(const std::string& name, const std::string& prefix) {
  const std::string text = page(name);
  const size_t at = text.find(prefix);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

// Runs of white space as one space.
std::string collapsed(const std::string& text) {
  return std::regex_replace(text, std::regex(R"(\s+)"), " ");
}

}  // namespace

TEST(RunOutputs, TheTableIsConsistentWithTheExportFormats) {
  std::set<std::string> names;
  for (const auto& o : run_outputs()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_FALSE(o.summary.empty()) << o.name;
    EXPECT_FALSE(o.writer.empty()) << o.name;
    if (o.export_format.empty()) continue;
    const out::ExportFormat* f = out::find_export_format(o.export_format);
    ASSERT_NE(f, nullptr) << o.name << ": " << o.export_format;
    EXPECT_EQ(o.writer, "export") << o.name;
    // The shown name has the format's extension (uav<K>.plan, routes.kml).
    EXPECT_EQ(o.name.substr(o.name.size() - f->extension().size() - 1), "." + f->extension()) << o.name;
  }
  // run asks export_all() for exactly the table's export files.
  const auto ea = run_export_all_options(out::ExportOptions{});
  std::vector<std::string> formats;
  for (const auto& f : ea.files) formats.push_back(f.format);
  EXPECT_EQ(formats, (std::vector<std::string>{"kml", "plan", "waypoints", "dji", "litchi"}));
  EXPECT_EQ(ea.quicklook_name, run_file::quicklook);
}

TEST(RunOutputs, NamesExpandPerUavAndDropWhatTheRunDoesNotWrite) {
  const out::RoutesDocument routes = test::sample_routes(test::sample_heat(), 2);
  const std::vector<std::string> all = run_output_names(routes, {});
  EXPECT_EQ(all, (std::vector<std::string>{"cells.gpkg", "classes.gpkg", "heat.tif", "heat.qml", "heat.class.qml",
                                           "routes.geojson", "routes.kml", "uav1.plan", "uav2.plan", "uav1.waypoints",
                                           "uav2.waypoints", "uav1.kmz", "uav2.kmz", "uav1.csv", "uav2.csv",
                                           "quicklook.png", "report.json", "mission.gpkg"}));
  RunFacts landcover_only;
  landcover_only.image = false;
  landcover_only.class_names = false;
  const auto fewer = run_output_names(routes, landcover_only);
  EXPECT_EQ(std::count(fewer.begin(), fewer.end(), "cells.gpkg"), 0);
  EXPECT_EQ(std::count(fewer.begin(), fewer.end(), "heat.class.qml"), 0);
  EXPECT_EQ(fewer.size(), all.size() - 2);
  const std::string summary = run_outputs_summary(routes, {});
  EXPECT_NE(summary.find("2 x uav<K>.plan"), std::string::npos) << summary;
  EXPECT_EQ(summary.rfind("cells.gpkg, classes.gpkg", 0), 0u) << summary;
}

TEST(RunOutputs, AMissingOutputIsAnInternalErrorNamingTheFile) {
  const std::string work = test::temp_dir("run-outputs-work");
  const std::vector<std::string> names = {"a.txt", "b.txt"};
  std::ofstream(work + "/a.txt") << "a";
  try {
    require_run_outputs(work, "/out/dir", names);
    FAIL() << "b.txt is missing";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Internal);
    EXPECT_EQ(int(e.code()), 1);
    const std::string what = e.what();
    EXPECT_NE(what.find("/out/dir/b.txt"), std::string::npos) << what;
    EXPECT_NE(what.find("expected output was not written"), std::string::npos) << what;
  }
  std::ofstream(work + "/b.txt") << "b";
  EXPECT_NO_THROW(require_run_outputs(work, "/out/dir", names));
}

TEST(RunOutputs, RunHelpAndTheReadmeListEveryOutput) {
  const auto help = test::run_heatcover({"run", "--help"});
  ASSERT_EQ(help.exit_code, 0) << help.err;
  // docs/run.md's table of the files written.
  const std::string section = doc_section("run", "## Files written");
  ASSERT_FALSE(section.empty());
  for (const auto& o : run_outputs()) {
    EXPECT_NE(help.out.find("  " + o.name + " "), std::string::npos) << o.name << "\n" << help.out;
    EXPECT_NE(section.find("`" + o.name + "`"), std::string::npos) << o.name << " is not in the table of docs/run.md";
  }
  EXPECT_NE(help.out.find(run_outputs_help()), std::string::npos);
}

TEST(PlannerRegistryCli, PlanHelpBenchHelpsErrorsAndReadmeNameEveryPlanner) {
  const auto plan = test::run_heatcover({"plan", "--help"});
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(plan.out.find(plan::planners_help()), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("lookahead"), std::string::npos);
  // The --algorithm option's own line (boost wraps it: compared with the spaces collapsed).
  EXPECT_NE(collapsed(plan.out).find("planner: " + plan::planner_list() + " "), std::string::npos) << plan.out;
  for (const char* bench : {"paper", "speed"}) {
    const auto b = test::run_heatcover({"bench", bench, "--help"});
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_NE(b.out.find(plan::paper_planner_list()), std::string::npos) << bench << "\n" << b.out;
  }
  const auto bad = test::run_heatcover({"bench", "paper", "--algorithm", "astar"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("unknown algorithm 'astar' (known: " + plan::planner_list() + ")"), std::string::npos)
      << bad.err;
  // docs/plan.md's option row and its descriptions.
  const std::string row = doc_line("plan", "| `--algorithm A` |");
  const std::string text = page("plan");
  for (const auto& e : plan::planner_registry()) {
    EXPECT_NE(row.find("`" + e.name + "`"), std::string::npos) << e.name << ": " << row;
    EXPECT_TRUE(text.find("- **" + e.name + "**") != std::string::npos ||
                text.find("(`--algorithm " + e.name + "`") != std::string::npos)
        << e.name << " is not described in docs/plan.md";
  }
}

// The QGIS plugin keeps no planner list of its own: it offers what `plan --algorithms`
// prints (tests/qgis/qgis_test.py checks the dialog's choices against it in QGIS).
TEST(PlannerRegistryCli, PlanAlgorithmsListsTheRegistryAndThePluginReadsIt) {
  const auto listed = test::run_heatcover({"plan", "--algorithms"});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  std::string expected;
  for (const auto& e : plan::planner_registry())
    expected += e.name + "\t" + e.summary + "\n";
  EXPECT_EQ(listed.out, expected);
  const std::string dir = std::string(HEATCOVER_SOURCE_DIR) + "/qgis/heatcover_provider/";
  const std::string algorithms = test::read_file(dir + "algorithms.py");
  EXPECT_NE(algorithms.find("planner_names()"), std::string::npos);
  EXPECT_NE(test::read_file(dir + "runner.py").find("\"plan\", \"--algorithms\""), std::string::npos);
  for (const auto& e : plan::planner_registry())
    EXPECT_EQ(algorithms.find("\"" + e.name + "\""), std::string::npos) << e.name << " is named in algorithms.py";
}

TEST(FormatRegistryCli, ExportFormatsHelpAndReadmeNameEveryFormat) {
  const auto formats = test::run_heatcover({"export", "--formats"});
  ASSERT_EQ(formats.exit_code, 0) << formats.err;
  EXPECT_EQ(formats.out, out::export_formats_help());
  const auto help = test::run_heatcover({"export", "--help"});
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help.out.find(out::export_formats_help()), std::string::npos) << help.out;
  const std::string row = doc_line("export", "The format comes from the extension of `-o` or from `-of`");
  for (const auto& f : out::export_formats())
    EXPECT_NE(row.find("`" + f.name + "`"), std::string::npos) << f.name << ": " << row;
  const auto bad = test::run_heatcover({"export", "routes.geojson", "-o", "x.kml", "-of", "shapefile"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("(formats: " + out::export_format_list() + ")"), std::string::npos) << bad.err;
}

// Nor a list of export formats: its export destination offers what `export --formats` prints
// (tests/qgis/qgis_test.py checks the dialog's file filter against it in QGIS).
TEST(FormatRegistryCli, ThePluginReadsTheFormatsFromTheBinary) {
  const std::string dir = std::string(HEATCOVER_SOURCE_DIR) + "/qgis/heatcover_provider/";
  const std::string algorithms = test::read_file(dir + "algorithms.py");
  EXPECT_NE(algorithms.find("export_formats()"), std::string::npos);
  EXPECT_NE(test::read_file(dir + "runner.py").find("\"export\", \"--formats\""), std::string::npos);
  // The export algorithm's class (plan's destination is routes.geojson, its one format).
  const size_t from = algorithms.find("class ExportAlgorithm");
  ASSERT_NE(from, std::string::npos);
  const std::string export_alg = algorithms.substr(from, algorithms.find("\nclass ", from + 1) - from);
  for (const auto& f : out::export_formats())
    for (const auto& ext : f.extensions)
      EXPECT_EQ(export_alg.find("(*." + ext + ")"), std::string::npos) << ext << " is named in ExportAlgorithm";
}
