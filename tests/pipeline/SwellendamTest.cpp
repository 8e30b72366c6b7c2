// The Swellendam sample (samples/swellendam) through the real binary: classify trained on
// the split=train features of its three label layers (hand-drawn polygons, OSM roads as
// lines, OSM buildings as points) through --class-map and --profile, scored on the cells
// the split=test features label (as classify itself labels them, from a second run on the
// test features). docs/samples.md "Swellendam", BENCHMARKS.md "Classification
// (Swellendam sample)".
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "support/SwellendamFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover::test;

namespace {
std::string q(const std::string& s) { return shell_quote(s); }

struct Cell {
  std::string cls;
  double heat = -1;
  bool labelled = false;
};
using Cells = std::map<std::pair<int, int>, Cell>;

// row, col, class, heat, labelled of every cell with a class (ogr2ogr to CSV).
Cells read_cells(const std::string& gpkg) {
  const RunResult r = run_shell("ogr2ogr -f CSV /vsistdout/ " + q(gpkg) +
                                " -sql \"SELECT row, col, class, heat, labelled FROM classes WHERE class IS NOT NULL\""
                                " | tail -n +2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string text = r.out;
  text.erase(std::remove(text.begin(), text.end(), '"'), text.end());
  std::replace(text.begin(), text.end(), ',', ' ');
  Cells cells;
  std::istringstream in(text);
  int row, col, labelled;
  Cell c;
  while (in >> row >> col >> c.cls >> c.heat >> labelled) {
    c.labelled = labelled != 0;
    cells[{row, col}] = c;
  }
  return cells;
}

struct SplitRun {
  RunResult result;
  Cells cells;
};

// classify over the features of the three layers with split = train and with split = test:
// run once per build by the fixture (support/SwellendamFixture.hpp), read here.
SplitRun read_split(const SwellendamSplit& s) {
  SplitRun run;
  run.result.exit_code = s.exit_code;
  run.result.err = s.err;
  if (run.result.exit_code == 0) run.cells = read_cells(s.cells);
  return run;
}

struct Trained {
  SplitRun train, test;
};
const Trained& trained() {
  static const Trained t = [] {
    Trained x;
    x.train = read_split(swellendam().train);
    x.test = read_split(swellendam().test);
    return x;
  }();
  return t;
}

std::map<std::string, int> labelled_per_class(const Cells& cells) {
  std::map<std::string, int> n;
  for (const auto& [rc, c] : cells)
    if (c.labelled) ++n[c.cls];
  return n;
}
}  // namespace

// The class map turns the OSM tags into classes: road cells come only from the OSM ways (lines,
// no hand label is a road), building cells from the footprints and the hand-drawn village;
// residential streets are mapped to `-` and label nothing. The profile file gives every class
// its heat (shrub, which the built-in fire table lacks, 0.5).
TEST(Swellendam, ClassMapAndLineLabelsLabelRoadsAndBuildings) {
  const Trained& t = trained();
  ASSERT_EQ(t.train.result.exit_code, 0) << t.train.result.err;
  ASSERT_EQ(t.test.result.exit_code, 0) << t.test.result.err;
  const auto train = labelled_per_class(t.train.cells);
  const auto test = labelled_per_class(t.test.cells);
  for (const char* cls : {"building", "road", "bare", "grass", "shrub", "tree", "water"}) {
    EXPECT_GT(train.count(cls) ? train.at(cls) : 0, 0) << cls;
    EXPECT_GT(test.count(cls) ? test.at(cls) : 0, 0) << cls;
  }
  // The OSM ways (trunk, unclassified and service roads; tracks and residential streets are
  // mapped to `-`) label 145 training and 90 test cells
  // (docs/experiments/classification-swellendam.md); a map or a line walk that dropped them
  // would leave none.
  EXPECT_GE(train.at("road"), 100);
  EXPECT_GE(test.at("road"), 60);
  const std::map<std::string, double> heat = {{"building", 1.0}, {"road", 0.8}, {"bare", 0.6}, {"grass", 0.6},
                                              {"shrub", 0.5},    {"tree", 0.4}, {"water", 0.2}};
  for (const SplitRun* run : {&t.train, &t.test}) {
    for (const auto& [rc, c] : run->cells) {
      if (c.labelled) {
        EXPECT_NEAR(c.heat, heat.at(c.cls), 1e-6) << c.cls << " at " << rc.first << "," << rc.second;
      }
    }
  }
}

// Trained on the train regions only, the model classifies the cells of the test regions
// (other zones of the scene, at least two cells away) at an accuracy well above chance
// (1 in 7). The floor sits below the measured 85.2% (76.6% before the colour invariants,
// docs/experiments/classification-swellendam.md).
TEST(Swellendam, HoldOutRegionsAboveFloor) {
  const Trained& t = trained();
  ASSERT_EQ(t.train.result.exit_code, 0) << t.train.result.err;
  ASSERT_EQ(t.test.result.exit_code, 0) << t.test.result.err;
  int right = 0, scored = 0;
  std::map<std::string, std::pair<int, int>> per_class;
  for (const auto& [rc, c] : t.test.cells) {
    if (!c.labelled) continue;
    const auto it = t.train.cells.find(rc);
    ASSERT_NE(it, t.train.cells.end()) << rc.first << "," << rc.second;
    EXPECT_FALSE(it->second.labelled) << "test cell " << rc.first << "," << rc.second << " labelled in training";
    const bool ok = it->second.cls == c.cls;
    right += ok;
    ++scored;
    per_class[c.cls].first += ok;
    ++per_class[c.cls].second;
  }
  std::string report;
  for (const auto& [cls, n] : per_class)
    report += cls + " " + std::to_string(n.first) + "/" + std::to_string(n.second) + " ";
  ASSERT_GT(scored, 200) << report;
  EXPECT_GE(double(right) / scored, 0.8) << right << "/" << scored << ": " << report;
  // Fynbos, pasture and plantation, which look alike at a glance, are told apart on their
  // held-out regions; the fallow field (bare) mostly, since the colour invariants (30 of
  // 47, none without: docs/experiments/classification-swellendam.md).
  ASSERT_TRUE(per_class.count("bare")) << report;
  EXPECT_GE(double(per_class.at("bare").first) / per_class.at("bare").second, 0.45) << "bare: " << report;
  for (const char* cls : {"shrub", "grass", "tree"}) {
    ASSERT_TRUE(per_class.count(cls)) << report;
    EXPECT_GE(double(per_class.at(cls).first) / per_class.at(cls).second, 0.7) << cls << ": " << report;
  }
  // The dams' cells (water with their banks) are water, not `unknown`: the novelty distance
  // weighs the features by how well they tell the classes apart (15 of 18; 11 with an
  // unweighted distance, which flagged 7 cells of the eastern dam).
  ASSERT_TRUE(per_class.count("water")) << report;
  EXPECT_GE(double(per_class.at("water").first) / per_class.at("water").second, 0.75) << "water: " << report;
}
