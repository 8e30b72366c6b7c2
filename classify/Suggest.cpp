#include "classify/Suggest.hpp"

#include <cpl_string.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>

#include "classify/ClassesLayer.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/GridCrs.hpp"
#include "geo/CellLayer.hpp"
#include "geo/Gdal.hpp"
#include "geo/StagedWrite.hpp"

namespace heatcover::classify {

SecondPlace second_place_scores(const geo::CellGrid& grid, const std::vector<int>& label_of_cell,
                                const cv::Mat& probabilities, const std::vector<int>& usable_index,
                                const std::vector<int>& regions_per_class) {
  SecondPlace out;
  std::vector<int> lonely;
  for (size_t c = 0; c < regions_per_class.size(); ++c)
    if (regions_per_class[c] == 1 && int(c) < probabilities.cols) lonely.push_back(int(c));
  out.classes = int(lonely.size());
  if (lonely.empty()) return out;
  const size_t cells = size_t(grid.rows) * size_t(grid.cols);
  out.score.assign(cells, 0.0f);
  out.class_of.assign(cells, -1);
  const auto beside = [&](int i, int label) {
    const int r = i / grid.cols, c = i % grid.cols;
    for (int rr = std::max(0, r - 2); rr <= std::min(grid.rows - 1, r + 2); ++rr)
      for (int cc = std::max(0, c - 2); cc <= std::min(grid.cols - 1, c + 2); ++cc)
        if (label_of_cell[size_t(rr * grid.cols + cc)] == label) return true;
    return false;
  };
  for (size_t row = 0; row < usable_index.size(); ++row) {
    const int i = usable_index[row];
    if (label_of_cell[size_t(i)] >= 0) continue;
    for (int label : lonely) {
      const float p = probabilities.at<float>(int(row), label);
      if (p > out.score[size_t(i)] && !beside(i, label)) {
        out.score[size_t(i)] = p;
        out.class_of[size_t(i)] = label;
      }
    }
  }
  return out;
}

std::vector<int> suggest_cells(const geo::CellGrid& grid, const SuggestCandidates& c, int n,
                               int* second_place_chosen) {
  std::vector<int> cand;
  const int cells = grid.rows * grid.cols;
  int usable = 0;
  for (int i = 0; i < cells; ++i) {
    if (!c.usable[size_t(i)]) continue;
    ++usable;
    if (!c.labelled[size_t(i)]) cand.push_back(i);
  }
  // Sought classes first (highest score), in index order before the sort below.
  std::vector<int> seek;
  if (c.second_place.size() == size_t(cells) && c.second_place_count > 0)
    for (int i : cand)
      if (c.second_place[size_t(i)] > 0) seek.push_back(i);
  std::stable_sort(seek.begin(), seek.end(),
                   [&](int a, int b) { return c.second_place[size_t(a)] > c.second_place[size_t(b)]; });
  // Unknown first, then lowest confidence; ties to the lower index.
  std::stable_sort(cand.begin(), cand.end(), [&](int a, int b) {
    if (c.unknown[size_t(a)] != c.unknown[size_t(b)]) return c.unknown[size_t(a)] > c.unknown[size_t(b)];
    return c.confidence[size_t(a)] < c.confidence[size_t(b)];
  });
  std::vector<int> chosen;
  if (second_place_chosen) *second_place_chosen = 0;
  if (n <= 0 || cand.empty()) return chosen;
  std::vector<uint8_t> taken(size_t(cells), 0);
  const double start = 0.5 * std::sqrt(double(usable) / n);
  // Takes cells of list in order until chosen holds upto, skipping those nearer than the
  // spacing to a chosen cell; the spacing halves until enough are found.
  auto pick = [&](const std::vector<int>& list, int upto) {
    double spacing = start;
    while (int(chosen.size()) < upto) {
      const double s2 = spacing * spacing;
      for (int i : list) {
        if (int(chosen.size()) >= upto) break;
        if (taken[size_t(i)]) continue;
        const int r = i / grid.cols, col = i % grid.cols;
        bool near = false;
        for (int j : chosen) {
          const double dr = r - j / grid.cols, dc = col - j % grid.cols;
          if (dr * dr + dc * dc < s2) {
            near = true;
            break;
          }
        }
        if (near) continue;
        taken[size_t(i)] = 1;
        chosen.push_back(i);
      }
      if (spacing < 1) break;  // every candidate has been considered at spacing 0 or 1
      spacing = spacing >= 2 ? spacing / 2 : 0;
    }
  };
  if (!seek.empty()) {
    pick(seek, std::min(n, c.second_place_count));
    if (second_place_chosen) *second_place_chosen = int(chosen.size());
  }
  pick(cand, n);
  return chosen;
}

std::vector<std::string> suggestion_reasons(const std::vector<int>& cells, int second_place_chosen,
                                            const SuggestCandidates& c, const SecondPlace& second,
                                            const std::vector<std::string>& class_names) {
  std::vector<std::string> out;
  for (size_t k = 0; k < cells.size(); ++k) {
    const size_t i = size_t(cells[k]);
    if (int(k) < second_place_chosen) {
      char p[16];
      std::snprintf(p, sizeof p, "%.2f", double(c.second_place[i]));
      out.push_back("likeliest '" + class_names[size_t(second.class_of[i])] +
                    "' away from its one labelled region (p = " + p + ")");
    } else {
      out.push_back(c.unknown[i] ? "unknown terrain" : "least confident");
    }
  }
  return out;
}

void write_suggestions_to(const geo::CellGrid& g, const std::vector<int>& cells,
                          const std::vector<std::string>& predicted, const std::vector<float>& confidence,
                          const std::vector<uint8_t>& unknown, const std::vector<std::string>& reason,
                          const std::string& temp_path, const std::string& path, const SuggestLayerOptions& o) {
  const DefaultStage stage("classify");
  geo::init_gdal();
  const std::string driver_name = classes_driver_for(path, o.format);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name.c_str());
  if (!driver) fail(ExitCode::Output, path, "GDAL has no " + driver_name + " driver");
  const bool geojson = driver_name == "GeoJSON";
  OGRSpatialReference grid_srs = geo::grid_srs(g, path);
  OGRSpatialReference target = grid_srs;
  if (geojson) {
    target = geo::wgs84();
  } else if (!o.crs_from.empty()) {
    geo::DatasetPtr labels = geo::open_vector(o.crs_from);
    if (labels->GetLayerCount() > 0)
      if (const OGRSpatialReference* s = labels->GetLayer(0)->GetSpatialRef()) target = *s;
  }
  target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo::TransformPtr to_layer;
  if (!target.IsSame(&grid_srs)) to_layer = geo::make_transform(grid_srs, target);

  geo::clear_gdal_error();
  geo::GdalStaging staged(temp_path, driver_name);
  geo::DatasetPtr ds(driver->Create(staged.path().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) fail(ExitCode::Output, path, "cannot create: " + geo::last_gdal_error());
  CPLStringList lco;
  if (geojson) lco.SetNameValue("RFC7946", "YES");
  OGRLayer* layer = ds->CreateLayer(kSuggestionsLayerName, &target, wkbPolygon, lco.List());
  if (!layer) fail(ExitCode::Output, path, "cannot create the layer: " + geo::last_gdal_error());
  auto add_field = [&](const char* name, OGRFieldType type, OGRFieldSubType sub = OFSTNone) {
    geo::create_field(layer, name, type, path, sub);
  };
  add_field("class", OFTString);
  add_field("priority", OFTInteger);
  add_field("predicted", OFTString);
  add_field("confidence", OFTReal);
  add_field("unknown", OFTInteger, OFSTBoolean);
  add_field("reason", OFTString);
  add_field("row", OFTInteger);
  add_field("col", OFTInteger);
  const bool transaction = ds->StartTransaction() == OGRERR_NONE;
  for (size_t k = 0; k < cells.size(); ++k) {
    const int i = cells[k];
    const int r = i / g.cols, c = i % g.cols;
    geo::FeaturePtr f(OGRFeature::CreateFeature(layer->GetLayerDefn()));
    f->SetFieldNull(f->GetFieldIndex("class"));
    f->SetField("priority", int(k) + 1);
    f->SetField("predicted", predicted[k].c_str());
    f->SetField("confidence", double(confidence[k]));
    f->SetField("unknown", int(unknown[k]));
    f->SetField("reason", reason[k].c_str());
    f->SetField("row", r);
    f->SetField("col", c);
    const std::unique_ptr<OGRPolygon> poly = geo::cell_polygon(g, r, c);
    if (to_layer && poly->transform(to_layer.get()) != OGRERR_NONE)
      fail(ExitCode::Crs, path, "cannot transform the cells to the labels' CRS");
    f->SetGeometry(poly.get());
    if (layer->CreateFeature(f.get()) != OGRERR_NONE)
      fail(ExitCode::Output, path, "cannot write a cell: " + geo::last_gdal_error());
  }
  if (transaction && ds->CommitTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, path, "cannot commit: " + geo::last_gdal_error());
  ds.reset();
  staged.finish(path);
}

}  // namespace heatcover::classify
