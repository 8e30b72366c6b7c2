#pragma once
// The bundled Haiti sample (UTM 18N, 515 x 403 px of 5 m, 4 bands, 3200 cells) trained
// once per build of heatcover and shared by every test program that needs a trained
// model, a heat raster or a report but does not test training itself.
//
// CTest runs every test in its own process, so a static "train once" in a test program
// would still train once per test. Instead the CTest fixture `haiti` (the test
// fixture.haiti, FIXTURES_SETUP) writes the files into the build tree; tests that use
// them declare FIXTURES_REQUIRED haiti (heatcover_add_gtest(... FIXTURES haiti)).
// Run directly (a gtest binary outside ctest), haiti() makes the files itself. Either way
// they are made under a file lock, stamped with the heatcover binary they came from, and
// made again when the binary changes, so no test reads a model of an older build.
#include <functional>
#include <string>
#include <vector>

namespace heatcover::test {

struct HaitiFixture {
  std::string image;         // samples/haiti/rgbn.tif
  std::string labels;        // samples/haiti/labels.geojson (hand-drawn polygons and road points, 6 classes)
  std::string small_labels;  // the labels' split=test regions only: trains in a fraction of the time
  std::string launch;        // samples/haiti/launch.geojson
  std::string dir;           // the fixture folder (read-only for tests: copy before changing)
  // From `classify IMAGE --labels LABELS` + haiti_classify_outputs(dir) (defaults otherwise):
  std::string model, heat, report, classes, probabilities, todo;
  std::string classify_stderr;  // what that classify printed
};

// The output options of the fixture's classify run, writing into dir: -o heat.tif --report
// report.json --save-model model.yml --classes-out classes.geojson --probabilities
// probabilities.tif --suggest 30 --suggest-out todo.gpkg. A test that compares its own
// training with the fixture's runs the same options.
std::vector<std::string> haiti_classify_outputs(const std::string& dir);

// The folder HEATCOVER_FIXTURE_DIR/NAME, made by make(work) (which writes into the empty
// folder work; its files are then moved into the fixture folder) when it is missing or
// stale: stamped with the heatcover binary and the inputs (size and modification time),
// made under a file lock. Shared by the fixtures of the samples (SwellendamFixture.hpp).
std::string make_fixture_once(const std::string& name, const std::vector<std::string>& inputs,
                              const std::function<void(const std::string& work)>& make);

// Makes the files if they are missing or stale, then returns their paths; aborts the test
// program with a message when heatcover fails on the sample.
const HaitiFixture& haiti();

// The CTest fixture `haiti-run` (needs `haiti`): the folder of one `run` on the sample with
// the fixture's model, `run IMAGE --model MODEL --launch-file LAUNCH --endurance 8km
// --reserve 20% --iterations 200 -q -o DIR` (haiti_run_args), made once per build like the
// files above. Read-only for tests. Aborts the test program when the run fails.
std::vector<std::string> haiti_run_args(const std::string& dir);
const std::string& haiti_run_dir();

}  // namespace heatcover::test
