#include "support/SwellendamFixture.hpp"

#include <fstream>
#include <vector>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

namespace heatcover::test {
namespace {

const std::string kDir = std::string(HEATCOVER_SAMPLES) + "/swellendam";
const std::string kImage = kDir + "/rgb.tif";
const char* const kLayers[] = {"labels", "osm_roads", "osm_buildings"};

// classify over the features of the three layers with split = `split`, into dir.
void classify_split(const std::string& dir, const std::string& split) {
  std::vector<std::string> args = {"classify", kImage};
  std::string err;
  for (const std::string layer : kLayers) {
    const std::string path = dir + "/" + split + "_" + layer + ".geojson";
    const RunResult c = run_shell("ogr2ogr -where \"split='" + split + "'\" " + shell_quote(path) + " " +
                                  shell_quote(kDir + "/" + layer + ".geojson"));
    if (c.exit_code != 0) err += "ogr2ogr " + layer + ": " + c.err;
    args.insert(args.end(), {"--labels", path});
  }
  args.insert(args.end(), {"--class-map", kDir + "/class_map.csv", "--profile", kDir + "/fire_fynbos.csv", "-o",
                           dir + "/" + split + "_heat.tif", "--classes-out", dir + "/" + split + "_cells.gpkg", "-q"});
  const RunResult r = run_heatcover(args);
  std::ofstream(dir + "/" + split + ".exit") << (err.empty() ? r.exit_code : 98) << "\n";
  std::ofstream(dir + "/" + split + ".stderr") << err << r.err;
}

SwellendamSplit read_split(const std::string& dir, const std::string& split) {
  SwellendamSplit s;
  const std::string exit_text = read_file(dir + "/" + split + ".exit");
  s.exit_code = exit_text.empty() ? -1 : std::stoi(exit_text);
  s.err = read_file(dir + "/" + split + ".stderr");
  s.heat = dir + "/" + split + "_heat.tif";
  s.cells = dir + "/" + split + "_cells.gpkg";
  return s;
}

}  // namespace

const SwellendamFixture& swellendam() {
  static const SwellendamFixture fixture = [] {
    std::vector<std::string> inputs = {kImage, kDir + "/class_map.csv", kDir + "/fire_fynbos.csv"};
    for (const std::string layer : kLayers) inputs.push_back(kDir + "/" + layer + ".geojson");
    SwellendamFixture f;
    f.dir = make_fixture_once("swellendam", inputs, [](const std::string& work) {
      classify_split(work, "train");
      classify_split(work, "test");
    });
    f.train = read_split(f.dir, "train");
    f.test = read_split(f.dir, "test");
    return f;
  }();
  return fixture;
}

}  // namespace heatcover::test
