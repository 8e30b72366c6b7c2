// The labelling loop end to end on a synthetic scene whose truth is known: labels ->
// --suggest -> the analyst fills the suggested cells' class from the truth -> retrain with
// both label files -> fewer unknown cells and a held-out accuracy that does not fall.
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>

#include <cstdint>

#include "classify/Classify.hpp"
#include "geo/Gdal.hpp"
#include "support/SyntheticRaster.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {
constexpr int kCells = 30, kPx = 8;  // 30 x 30 cells of 8 x 8 pixels of 5 m (40 m cells)

// Truth: the top two thirds are tree | bare | water by column; the bottom third is grass,
// terrain no initial label covers.
std::string truth(int row, int col) {
  if (row >= 20) return "grass";
  return col < 10 ? "tree" : col < 20 ? "bare" : "water";
}

double noise(int x, int y, int b) {
  uint32_t h = uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^ uint32_t(b + 1) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return double(h % 1000) / 1000.0 - 0.5;
}

std::string scene() {
  test::SyntheticRaster r;
  r.path = "/vsimem/loop-scene.tif";
  r.width = r.height = kCells * kPx;
  r.bands = 3;
  r.gt = {500000, 5, 0, 5000000, 0, -5};
  r.colour = {GCI_RedBand, GCI_GreenBand, GCI_BlueBand};
  r.value = [](int b, int x, int y) {
    const std::string t = truth(y / kPx, x / kPx);
    const double base[4][3] = {{40, 90, 40}, {170, 160, 150}, {30, 50, 110}, {200, 190, 60}};
    const double amp[4] = {40, 90, 10, 60};
    const int k = t == "tree" ? 0 : t == "bare" ? 1 : t == "water" ? 2 : 3;
    return base[k][b] + amp[k] * noise(x, y, b);
  };
  return test::write_raster(r);
}

// Cell polygons with a class field, in the grid CRS.
void write_labels(const std::string& path, const std::vector<std::array<int, 2>>& cells) {
  test::VectorLayerSpec spec;
  spec.layer = "labels";
  spec.srs = test::epsg(32633);
  spec.type = wkbPolygon;
  spec.fields = {{"class", OFTString}};
  std::vector<test::VectorFeature> features;
  for (const auto& rc : cells) {
    const double x0 = 500000 + rc[1] * 40.0, y0 = 5000000 - rc[0] * 40.0;
    features.push_back({test::rectangle_wkt(x0, y0 - 40, x0 + 40, y0), {{"class", truth(rc[0], rc[1])}}});
  }
  test::write_vector(path, spec, features);
}

// Fills the empty `class` of the suggested cells from the truth, as the analyst would in QGIS.
int fill_from_truth(const std::string& path) {
  geo::DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, nullptr, nullptr, nullptr)));
  if (!ds) return -1;
  OGRLayer* layer = ds->GetLayer(0);
  std::vector<std::pair<GIntBig, std::string>> fills;
  int filled = 0;
  layer->ResetReading();
  for (geo::FeaturePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
    if (f->IsFieldSetAndNotNull(f->GetFieldIndex("class"))) return -2;  // must come empty
    f->SetField("class", truth(f->GetFieldAsInteger("row"), f->GetFieldAsInteger("col")).c_str());
    if (layer->SetFeature(f.get()) != OGRERR_NONE) return -3;
    ++filled;
  }
  return filled;
}

// Share of the cells labelled in neither round whose class band is the truth ("unknown"
// counts as wrong).
double held_out_accuracy(const ClassifyResult& r, const std::vector<uint8_t>& excluded) {
  int right = 0, scored = 0;
  for (int i = 0; i < kCells * kCells; ++i) {
    if (excluded[size_t(i)] || r.heat.heat[size_t(i)] < 0) continue;
    ++scored;
    right += r.heat.class_names[r.heat.class_index[size_t(i)]] == truth(i / kCells, i % kCells);
  }
  return scored ? double(right) / scored : 0.0;
}
}  // namespace

TEST(SuggestLoop, FilledSuggestionsReduceUnknownCellsAndKeepHeldOutAccuracy) {
  const std::string dir = test::temp_dir("suggest-loop");
  const std::string image = scene();
  // Initial labels: small patches of tree, bare and water (two each), none in the grass.
  std::vector<std::array<int, 2>> initial;
  for (int base_row : {2, 12})
    for (int base_col : {3, 13, 23})
      for (int dr = 0; dr < 2; ++dr)
        for (int dc = 0; dc < 2; ++dc) initial.push_back({base_row + dr, base_col + dc});
  write_labels(dir + "/labels.gpkg", initial);

  ClassifyOptions o;
  o.image = image;
  o.labels = dir + "/labels.gpkg";
  o.output = dir + "/heat1.tif";
  o.suggest = 30;
  o.suggest_out = dir + "/todo.gpkg";
  const ClassifyResult first = run_classify(o);
  ASSERT_EQ(first.suggested.size(), 30u);
  EXPECT_GT(first.unknown_cells, 0) << first.summary;
  // The grass is unseen terrain: its cells are flagged unknown more often than the others,
  // and suggestions reach it.
  int grass = 0, grass_unknown = 0, other = 0, other_unknown = 0, grass_suggested = 0;
  for (int i = 0; i < kCells * kCells; ++i) {
    const bool unknown = first.heat.class_names[first.heat.class_index[size_t(i)]] == "unknown";
    (truth(i / kCells, i % kCells) == "grass" ? grass : other) += 1;
    (truth(i / kCells, i % kCells) == "grass" ? grass_unknown : other_unknown) += unknown;
  }
  for (int i : first.suggested) grass_suggested += truth(i / kCells, i % kCells) == "grass";
  EXPECT_GT(double(grass_unknown) / grass, double(other_unknown) / other) << first.summary;
  EXPECT_GE(grass_suggested, 3) << first.summary;

  // The analyst fills the layer and passes it back as a second --labels.
  ASSERT_EQ(fill_from_truth(dir + "/todo.gpkg"), 30);
  ClassifyOptions again = o;
  again.more_labels = {dir + "/todo.gpkg"};
  again.output = dir + "/heat2.tif";
  again.suggest = 0;
  again.suggest_out.clear();
  const ClassifyResult second = run_classify(again);
  EXPECT_EQ(second.labelled_cells, first.labelled_cells + 30);

  std::vector<uint8_t> excluded(size_t(kCells * kCells), 0);
  for (const auto& rc : initial) excluded[size_t(rc[0] * kCells + rc[1])] = 1;
  for (int i : first.suggested) excluded[size_t(i)] = 1;
  const double before = held_out_accuracy(first, excluded), after = held_out_accuracy(second, excluded);
  EXPECT_LT(second.unknown_cells, first.unknown_cells) << first.summary << "\n" << second.summary;
  EXPECT_GE(after, before) << before << " -> " << after;
  RecordProperty("held_out_before", std::to_string(before));
  RecordProperty("held_out_after", std::to_string(after));
  test::remove_raster(image);
}
