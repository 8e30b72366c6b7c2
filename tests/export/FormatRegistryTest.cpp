// The export format registry (export/FormatRegistry.hpp): the product's formats are
// consistent and round-trip name -> extension -> format, and formats registered from
// outside the library (ToyFormat.cpp, one line each) are reached through the same lookups,
// by export_routes() and export_all().
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "core/Text.hpp"
#include "export/FormatRegistry.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

bool is_toy(const ExportFormat& f) { return f.name.rfind("toy", 0) == 0; }

template <typename Fn>
ExitCode code_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.code();
  }
  return ExitCode::Ok;
}

}  // namespace

TEST(FormatRegistry, EveryFormatRoundTripsThroughItsNameAliasesAndExtensions) {
  std::set<std::string> keys;
  for (const auto& f : export_formats()) {
    EXPECT_FALSE(f.summary.empty()) << f.name;
    ASSERT_FALSE(f.extensions.empty()) << f.name;
    EXPECT_TRUE(f.per_uav ? bool(f.uav_text) || bool(f.uav_files) : bool(f.write_file)) << f.name;
    EXPECT_EQ(bool(f.uav_files), bool(f.uav_file_count)) << f.name;
    EXPECT_EQ(&export_format_from_name(f.name), &f);
    EXPECT_EQ(&export_format_from_name(upper(f.name)), &f);  // case-insensitive
    EXPECT_EQ(&export_format_from_name(f.extension()), &f) << f.name;
    EXPECT_EQ(&export_format_from_path("dir/x." + f.extension()), &f) << f.name;
    for (const auto& e : f.extensions) EXPECT_EQ(&export_format_from_path("A/B." + e), &f) << e;
    for (const auto& a : f.aliases) EXPECT_EQ(&export_format_from_name(a), &f) << a;
    EXPECT_TRUE(keys.insert(lower(f.name)).second) << f.name;
    for (const auto& a : f.aliases) EXPECT_TRUE(keys.insert(lower(a)).second) << a;
  }
}

TEST(FormatRegistry, TheProductsFormatsAsBefore) {
  std::vector<std::string> names, extensions, per_uav;
  for (const auto& f : export_formats()) {
    if (is_toy(f)) continue;
    names.push_back(f.name);
    extensions.push_back(f.extension());
    if (f.per_uav) per_uav.push_back(f.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"kml", "gpx", "plan", "waypoints", "gpkg", "geojson", "dji", "litchi"}));
  EXPECT_EQ(extensions, (std::vector<std::string>{"kml", "gpx", "plan", "waypoints", "gpkg", "geojson", "kmz", "csv"}));
  EXPECT_EQ(per_uav, (std::vector<std::string>{"plan", "waypoints", "dji", "litchi"}));
  // The names -of has always accepted.
  for (const auto& [alias, name] : std::vector<std::pair<std::string, std::string>>{
           {"LIBKML", "kml"}, {"qgc", "plan"}, {"qgroundcontrol", "plan"}, {"wpl", "waypoints"}, {"qgc-wpl", "waypoints"},
           {"mission-planner", "waypoints"}, {"geopackage", "gpkg"}, {"json", "geojson"}})
    EXPECT_EQ(export_format_from_name(alias).name, name) << alias;
  EXPECT_EQ(export_format_from_path("a/b.JSON").name, "geojson");
}

TEST(FormatRegistry, MessagesAndHelpListEveryRegisteredFormat) {
  const std::string help = export_formats_help();
  EXPECT_EQ(std::count(help.begin(), help.end(), '\n'), long(export_formats().size()));
  for (const auto& f : export_formats()) {
    EXPECT_NE(help.find("  " + f.name + " "), std::string::npos) << f.name << "\n" << help;
    EXPECT_NE(help.find("." + f.extension()), std::string::npos) << f.name;
    EXPECT_NE(help.find(f.summary), std::string::npos) << f.name;
  }
  try {
    export_format_from_name("shapefile");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("unknown export format 'shapefile' (formats: " + export_format_list() + ")"),
              std::string::npos)
        << e.what();
  }
  try {
    export_format_from_path("x/y.shp");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    const std::string what = e.what();
    for (const auto& f : export_formats()) EXPECT_NE(what.find("." + f.extension()), std::string::npos) << what;
  }
  try {
    export_format_from_path("x/noext");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-of " + export_format_list("|")), std::string::npos) << e.what();
  }
}

TEST(FormatRegistry, RefusesClashesAndIncompleteEntries) {
  const size_t before = export_formats().size();
  auto write = [](const ExportJob&, const std::string&) {};
  for (const ExportFormat& bad : {ExportFormat{"kml2", {"KML"}, {"kml2"}, "alias taken", false, write, nullptr, nullptr, nullptr},
                                  ExportFormat{"gpx2", {}, {"gpx"}, "extension taken", false, write, nullptr, nullptr, nullptr},
                                  ExportFormat{"noext", {}, {}, "no extension", false, write, nullptr, nullptr, nullptr},
                                  ExportFormat{"nowriter", {}, {"nw"}, "no writer", false, nullptr, nullptr, nullptr, nullptr},
                                  ExportFormat{"", {}, {"nn"}, "no name", false, write, nullptr, nullptr, nullptr},
                                  ExportFormat{"nocount", {}, {"nc"}, "files without their count", true, nullptr, nullptr,
                                               [](const ExportJob&, const UavRoute&) { return std::vector<std::string>{}; }, nullptr}})
    EXPECT_EQ(code_of([&] { register_export_format(bad); }), ExitCode::Internal) << bad.summary;
  EXPECT_EQ(export_formats().size(), before);
}

// ToyFormat.cpp's two lines: the toys are listed after the product's formats and written
// by export_routes() and export_all() like the others.
class ToyFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    routes = test::sample_routes(test::sample_heat(), 2);
    dir = test::temp_dir("toy-format");
  }
  RoutesDocument routes;
  std::string dir;
};

TEST_F(ToyFormats, ASingleFileFormatFromOutsideIsWrittenByExtensionAndByName) {
  ASSERT_NE(find_export_format("toy-csv"), nullptr);
  EXPECT_EQ(export_format_from_path("m.TOY").name, "toy-csv");
  EXPECT_EQ(export_formats().front().name, "kml");  // the built-ins stay first
  size_t points = 0;
  for (const auto& u : routes.uavs) points += u.points.size();
  ExportOptions o;
  EXPECT_EQ(export_routes(routes, dir + "/m.toy", o), std::vector<std::string>{dir + "/m.toy"});
  const std::string text = test::read_file(dir + "/m.toy");
  EXPECT_EQ(text.rfind("uav,seq,lon,lat\n", 0), 0u) << text;
  EXPECT_EQ(size_t(std::count(text.begin(), text.end(), '\n')), points + 1);
  o.format = "toycsv";  // the alias, as -of gives it
  o.uav = 2;
  export_routes(routes, dir + "/noext", o);
  const std::string one = test::read_file(dir + "/noext");
  EXPECT_EQ(size_t(std::count(one.begin(), one.end(), '\n')), routes.uavs[1].points.size() + 1);
  // Like every format: an existing target is refused without --overwrite.
  EXPECT_EQ(code_of([&] { export_routes(routes, dir + "/m.toy", ExportOptions{}); }), ExitCode::Output);
}

TEST_F(ToyFormats, APerUavFormatFromOutsideWritesOneFilePerUavAndGoesIntoExportAll) {
  const auto written = export_routes(routes, dir + "/m.toyuav", ExportOptions{});
  EXPECT_EQ(written, (std::vector<std::string>{dir + "/m-uav1.toyuav", dir + "/m-uav2.toyuav"}));
  EXPECT_EQ(test::read_file(dir + "/m-uav2.toyuav"),
            "uav 2: " + std::to_string(routes.uavs[1].points.size()) + " waypoints\n");
  ExportAllOptions all;
  all.files = {{"toy-csv", "routes.toy"}, {"toy-uav", ""}};
  all.quicklook = false;
  const std::string out = dir + "/all";
  std::filesystem::create_directories(out);
  EXPECT_EQ(export_all_names(routes, all), (std::vector<std::string>{"routes.toy", "uav1.toyuav", "uav2.toyuav"}));
  export_all(routes, out, all);
  EXPECT_EQ(test::list_dir(out), (std::vector<std::string>{"routes.toy", "uav1.toyuav", "uav2.toyuav"}));
}
