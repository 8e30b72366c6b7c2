#include "classify/Labels.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "classify/ClassMap.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "geo/GridCrs.hpp"
#include "geo/CellLayer.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {

// Collects the points and areal parts of any geometry (multi-parts, collections).
void collect_parts(const OGRGeometry* g, std::vector<const OGRPoint*>& points,
                   std::vector<const OGRGeometry*>& areas, std::vector<const OGRLineString*>& lines) {
  if (!g || g->IsEmpty()) return;
  const auto type = wkbFlatten(g->getGeometryType());
  if (type == wkbPoint) {
    points.push_back(g->toPoint());
  } else if (type == wkbLineString) {
    lines.push_back(g->toLineString());
  } else if (type == wkbPolygon || type == wkbCurvePolygon || type == wkbMultiPolygon ||
             type == wkbMultiSurface) {
    areas.push_back(g);
  } else if (OGR_GT_IsSubClassOf(type, wkbGeometryCollection)) {
    for (const OGRGeometry* part : *g->toGeometryCollection()) collect_parts(part, points, areas, lines);
  }
}

}  // namespace

int CellLabels::labelled_cells() const {
  return int(std::count_if(cell_class.begin(), cell_class.end(), [](int c) { return c >= 0; }));
}

CellLabels read_labels(const std::string& path, const geo::CellGrid& grid, const HeatProfile& profile,
                       const LabelOptions& o) {
  const DefaultStage stage("classify");
  if (o.footprints.enabled) return footprint_labels(path, grid, profile, o);
  geo::DatasetPtr ds = geo::open_vector(path);
  OGRLayer* layer = nullptr;
  if (!o.layer.empty()) {
    layer = ds->GetLayerByName(o.layer.c_str());
    if (!layer) fail(ExitCode::Data, path, "no layer named '" + o.layer + "'");
  } else {
    if (ds->GetLayerCount() < 1) fail(ExitCode::Data, path, "no vector layer");
    layer = ds->GetLayer(0);
  }
  if (layer->GetFeatureCount(TRUE) == 0)
    fail(ExitCode::Data, path, std::string("the label layer '") + layer->GetName() + "' is empty (no features)");
  OGRFeatureDefn* defn = layer->GetLayerDefn();
  std::string names;
  for (int i = 0; i < defn->GetFieldCount(); ++i)
    names += (i ? ", " : "") + std::string(defn->GetFieldDefn(i)->GetNameRef());
  ClassMap map;
  std::vector<int> map_field;  // layer field index of each rule's field, -1 = not in the layer
  if (!o.class_map.empty()) {
    map = load_class_map(o.class_map);
    check_class_map(map, profile);
    bool any = false;
    std::string wanted;
    std::set<std::string> listed;
    for (const ClassMapRule& r : map.rules) {
      map_field.push_back(defn->GetFieldIndex(r.field.c_str()));
      any = any || map_field.back() >= 0;
      if (listed.insert(r.field).second) wanted += (wanted.empty() ? "" : ", ") + r.field;
    }
    if (!any)
      fail(ExitCode::Data, path,
           "none of the class map's fields (" + wanted + ") is in the layer (fields: " +
               (names.empty() ? "none" : names) + "); check " + o.class_map);
  }
  const std::string class_source = map.empty() ? "'" + o.class_field + "'" : "class map " + o.class_map;
  int field = map.empty() ? defn->GetFieldIndex(o.class_field.c_str()) : -1;
  if (map.empty() && field < 0) {
    fail(ExitCode::Data, path,
         "field '" + o.class_field + "' not found (fields: " + (names.empty() ? "none" : names) +
             "); choose one with --class-field");
  }

  OGRSpatialReference grid_srs = geo::grid_srs(grid, "");
  geo::TransformPtr transform;
  if (const OGRSpatialReference* layer_srs = layer->GetSpatialRef()) {
    OGRSpatialReference src(*layer_srs);
    src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (!src.IsSame(&grid_srs)) transform = geo::make_transform(src, grid_srs);
  } else {
    log_warning(path + ": labels have no CRS; assuming the grid CRS");
  }

  CellLabels out;
  const size_t n_cells = size_t(grid.rows) * grid.cols;
  out.cell_class.assign(n_cells, -1);
  out.cell_area.assign(n_cells, -1);
  std::vector<uint8_t> conflict(n_cells, 0);
  std::set<std::string> unknown;
  // Lines and other non-areal geometries cannot label a cell; self-intersecting polygons are
  // repaired (OGR MakeValid) because GEOS refuses to intersect them.
  int wrong_type = 0, repaired = 0;
  std::set<std::string> wrong_type_names;
  const double cell_area = grid.cell_size_m * grid.cell_size_m;

  auto assign = [&](int row, int col, int cls, int area = -1) {
    const size_t i = size_t(row) * grid.cols + col;
    if (out.cell_class[i] < 0 && !conflict[i]) {
      out.cell_class[i] = cls;
      out.cell_area[i] = area;
    } else if (out.cell_class[i] != cls) {
      conflict[i] = 1;
    }
  };

  layer->ResetReading();
  for (geo::FeaturePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
    ++out.features;
    std::string name;
    if (!map.empty()) {
      const ClassMapRule* rule = map.match([&](size_t k) -> const char* {
        const int idx = map_field[k];
        return idx >= 0 && f->IsFieldSetAndNotNull(idx) ? f->GetFieldAsString(idx) : nullptr;
      });
      if (!rule || rule->cls == "-") {
        ++out.features_without_class;
        continue;
      }
      name = rule->cls;
    } else {
      if (!f->IsFieldSetAndNotNull(field) || std::string(f->GetFieldAsString(field)).empty()) {
        ++out.features_without_class;
        continue;
      }
      name = f->GetFieldAsString(field);
    }
    const int cls = profile.index_of(name);
    if (cls < 0) {
      unknown.insert(name);
      continue;
    }
    OGRGeometry* geom = f->GetGeometryRef();
    if (!geom || geom->IsEmpty()) {
      ++out.features_outside;
      continue;
    }
    std::unique_ptr<OGRGeometry> g(geom->clone());
    if (transform && g->transform(transform.get()) != OGRERR_NONE)
      fail(ExitCode::Crs, path,
           "cannot transform feature " + std::to_string(f->GetFID()) + " to the grid CRS");
    if (OGR_GT_IsCurve(g->getGeometryType()) || OGR_GT_IsSurface(g->getGeometryType()) ||
        g->hasCurveGeometry()) {
      std::unique_ptr<OGRGeometry> linear(g->getLinearGeometry());
      if (linear) g = std::move(linear);
    }
    if (wkbFlatten(g->getGeometryType()) != wkbPoint && !g->IsValid()) {
      std::unique_ptr<OGRGeometry> fixed(g->MakeValid());
      if (fixed && !fixed->IsEmpty()) {
        g = std::move(fixed);
        ++repaired;
      }
    }
    std::vector<const OGRPoint*> points;
    std::vector<const OGRGeometry*> areas;
    std::vector<const OGRLineString*> lines;
    collect_parts(g.get(), points, areas, lines);
    if (points.empty() && areas.empty() && lines.empty()) {
      ++wrong_type;
      wrong_type_names.insert(OGRGeometryTypeToName(geom->getGeometryType()));
      continue;
    }
    bool touched = false;
    for (const OGRPoint* p : points) {
      if (auto rc = grid.cell_at(p->getX(), p->getY())) {
        assign((*rc)[0], (*rc)[1], cls);
        touched = true;
      }
    }
    // A line (a road drawn as a line, an OSM way) labels every cell it crosses: walked in
    // steps of 1/8 cell, each cell once per feature.
    for (const OGRLineString* line : lines) {
      std::set<size_t> crossed;
      const double step = grid.cell_size_m / 8.0;
      for (int k = 0; k + 1 < line->getNumPoints(); ++k) {
        const double x0 = line->getX(k), y0 = line->getY(k), x1 = line->getX(k + 1), y1 = line->getY(k + 1);
        const double len = std::hypot(x1 - x0, y1 - y0);
        const int steps = std::max(1, int(std::ceil(len / step)));
        if (steps > 10'000'000) continue;  // a segment far longer than any scene
        for (int t = 0; t <= steps; ++t) {
          const double u = double(t) / steps;
          if (auto rc = grid.cell_at(x0 + u * (x1 - x0), y0 + u * (y1 - y0)))
            crossed.insert(size_t((*rc)[0]) * grid.cols + (*rc)[1]);
        }
      }
      if (line->getNumPoints() == 1)
        if (auto rc = grid.cell_at(line->getX(0), line->getY(0))) crossed.insert(size_t((*rc)[0]) * grid.cols + (*rc)[1]);
      for (size_t i : crossed) assign(int(i / grid.cols), int(i % grid.cols), cls);
      touched = touched || !crossed.empty();
    }
    for (const OGRGeometry* a : areas) {
      OGREnvelope env;
      a->getEnvelope(&env);
      const int c0 = std::max(0, int(std::floor((env.MinX - grid.origin_x) / grid.cell_size_m)));
      const int c1 = std::min(grid.cols - 1, int(std::floor((env.MaxX - grid.origin_x) / grid.cell_size_m)));
      const int r0 = std::max(0, int(std::floor((grid.origin_y - env.MaxY) / grid.cell_size_m)));
      const int r1 = std::min(grid.rows - 1, int(std::floor((grid.origin_y - env.MinY) / grid.cell_size_m)));
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          auto cell = geo::cell_polygon(grid, r, c);
          geo::clear_gdal_error();
          std::unique_ptr<OGRGeometry> inter(a->Intersection(cell.get()));
          if (!inter) continue;
          double area = 0;
          const auto t = wkbFlatten(inter->getGeometryType());
          if (t == wkbPolygon || t == wkbMultiPolygon || OGR_GT_IsSubClassOf(t, wkbGeometryCollection) ||
              OGR_GT_IsSurface(t))
            area = OGR_G_Area(OGRGeometry::ToHandle(inter.get()));
          if (area >= o.min_cover * cell_area - 1e-6) {
            assign(r, c, cls, out.features - 1);
            touched = true;
          }
        }
      }
      if (r0 <= r1 && c0 <= c1) touched = true;  // inside the grid, even if covering < half a cell
    }
    if (!touched) ++out.features_outside;
  }

  if (!unknown.empty()) {
    std::string list;
    for (const auto& u : unknown) list += (list.empty() ? "'" : ", '") + u + "'";
    fail(ExitCode::Data, path,
         "unknown class " + list + " (field '" + o.class_field + "'; the " + profile.name +
             " profile knows: " + profile.known_classes() + "; use --profile FILE.csv for other classes)");
  }
  for (size_t i = 0; i < n_cells; ++i)
    if (conflict[i]) {
      out.cell_class[i] = -1;
      out.cell_area[i] = -1;
      ++out.conflicting_cells;
    }
  if (out.features == 0) fail(ExitCode::Data, path, "the label layer has no features");
  std::string type_list;
  for (const auto& t : wrong_type_names) type_list += (type_list.empty() ? "" : ", ") + t;
  if (wrong_type > 0 && wrong_type == out.features - out.features_without_class)
    fail(ExitCode::Data, path,
         "no point or polygon labels (geometry type " + type_list +
             "); label cells with points inside them, lines crossing them or polygons covering them");
  if (wrong_type > 0)
    log_warning(path + ": " + std::to_string(wrong_type) + " label features of geometry type " +
                           type_list + " were ignored (only points, lines and polygons label cells)");
  if (repaired > 0)
    log_warning(path + ": " + std::to_string(repaired) +
                           " invalid (e.g. self-intersecting) label polygons were repaired with MakeValid");
  if (out.features_outside == out.features - out.features_without_class - wrong_type && out.features_outside > 0)
    fail(ExitCode::Data, path,
         "no label falls inside the image grid (" + std::to_string(out.features_outside) +
             " features, all outside; check the labels' CRS)");
  if (out.features_outside > 0)
    log_warning(path + ": " + std::to_string(out.features_outside) +
                           " label features lie outside the image grid and were ignored");
  if (out.features_without_class > 0)
    log_warning(path + ": " + std::to_string(out.features_without_class) +
                           (map.empty() ? " label features have an empty '" + o.class_field + "'"
                                        : " label features match no class of " + class_source) +
                           " and were ignored");
  if (out.conflicting_cells > 0)
    log_warning(path + ": " + std::to_string(out.conflicting_cells) +
                           " cells have labels of different classes and were ignored");
  return out;
}

}  // namespace heatcover::classify
