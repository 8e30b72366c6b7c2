// The footprint-to-cell rule of classify/Footprints.hpp: OGR reads and transforms the
// footprints, GEOS (through OGR) intersects each with the cells its envelope touches.
#include "classify/Footprints.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "classify/ClassMap.hpp"
#include "classify/Labels.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "geo/CellLayer.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"

namespace heatcover::classify {
namespace {

// Side of the blocks of cells that make labelled regions (classify's region folds).
constexpr int kRegionCells = 3;

// The class of one footprint: from the class map, or the class field; "" = none.
struct ClassSource {
  ClassMap map;
  std::vector<int> map_field;
  int field = -1;
  std::string class_of(OGRFeature& f) const {
    if (!map.empty()) {
      const ClassMapRule* rule = map.match([&](size_t k) -> const char* {
        const int idx = map_field[k];
        return idx >= 0 && f.IsFieldSetAndNotNull(idx) ? f.GetFieldAsString(idx) : nullptr;
      });
      return rule && rule->cls != "-" ? rule->cls : "";
    }
    return f.IsFieldSetAndNotNull(field) ? f.GetFieldAsString(field) : "";
  }
};

ClassSource class_source(OGRLayer& layer, const std::string& path, const HeatProfile& profile,
                         const LabelOptions& o) {
  OGRFeatureDefn* defn = layer.GetLayerDefn();
  std::string names;
  for (int i = 0; i < defn->GetFieldCount(); ++i)
    names += (i ? ", " : "") + std::string(defn->GetFieldDefn(i)->GetNameRef());
  if (names.empty()) names = "none";
  ClassSource s;
  if (o.class_map.empty()) {
    s.field = defn->GetFieldIndex(o.class_field.c_str());
    if (s.field < 0)
      fail(ExitCode::Data, path, "field '" + o.class_field + "' not found (fields: " + names + "); choose one with --class-field");
    return s;
  }
  s.map = load_class_map(o.class_map);
  check_class_map(s.map, profile);
  bool any = false;
  for (const ClassMapRule& r : s.map.rules) {
    s.map_field.push_back(defn->GetFieldIndex(r.field.c_str()));
    any = any || s.map_field.back() >= 0;
  }
  if (!any) fail(ExitCode::Data, path, "none of the class map's fields is in the layer (fields: " + names + "); check " + o.class_map);
  return s;
}

// The footprint as a valid areal geometry in the grid CRS; nullptr when it has no area.
std::unique_ptr<OGRGeometry> areal(const OGRGeometry* geom, OGRCoordinateTransformation* transform,
                                   const std::string& path, long long fid) {
  if (!geom || geom->IsEmpty()) return nullptr;
  std::unique_ptr<OGRGeometry> g(geom->clone());
  if (transform && g->transform(transform) != OGRERR_NONE)
    fail(ExitCode::Crs, path, "cannot transform footprint " + std::to_string(fid) + " to the grid CRS");
  if (g->hasCurveGeometry()) g.reset(g->getLinearGeometry());
  if (!g) return nullptr;
  const auto type = wkbFlatten(g->getGeometryType());
  if (!OGR_GT_IsSurface(type) && type != wkbMultiPolygon && type != wkbMultiSurface) return nullptr;
  if (!g->IsValid()) {
    std::unique_ptr<OGRGeometry> fixed(g->MakeValid());
    if (fixed && !fixed->IsEmpty()) g = std::move(fixed);
  }
  return g;
}

double area_of(const OGRGeometry* g) {
  if (!g || g->IsEmpty()) return 0;
  const auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPolygon || t == wkbMultiPolygon || OGR_GT_IsSubClassOf(t, wkbGeometryCollection) || OGR_GT_IsSurface(t))
    return OGR_G_Area(OGRGeometry::ToHandle(const_cast<OGRGeometry*>(g)));
  return 0;
}

// The class of a building cell: of the classes present, the one whose heat is nearest to the
// area-weighted mean heat; the higher heat on a tie (within 1e-6, as areas after a
// reprojection are).
int graded_class(const std::vector<double>& area_of_class, const HeatProfile& profile) {
  double total = 0, weighted = 0;
  for (size_t k = 0; k < area_of_class.size(); ++k) {
    total += area_of_class[k];
    weighted += area_of_class[k] * profile.heat(int(k));
  }
  const double mean = weighted / total;
  int best = -1;
  for (size_t k = 0; k < area_of_class.size(); ++k) {
    if (area_of_class[k] <= 0) continue;
    const double d = std::abs(profile.heat(int(k)) - mean), h = profile.heat(int(k));
    if (best < 0) {
      best = int(k);
      continue;
    }
    const double bd = std::abs(profile.heat(best) - mean), bh = profile.heat(best);
    if (d < bd - 1e-6 || (std::abs(d - bd) <= 1e-6 && h > bh)) best = int(k);
  }
  return best;
}

}  // namespace

std::string FootprintCounts::summary() const {
  std::string s = std::to_string(buildings) + " footprints (" + std::to_string(buildings_without_class) +
                  " without a class): kept " + std::to_string(building_cells) + " building cells and " +
                  std::to_string(open_cells) + " open cells; dropped " + std::to_string(dropped_small_share) +
                  " cells under the building share and " + std::to_string(dropped_unclassified) +
                  " with unclassified buildings only; " + std::to_string(outside_extent) +
                  " outside the footprints' extent";
  if (empty_cells > 0) s += ", " + std::to_string(empty_cells) + " without a building left unlabelled (no --open-class)";
  return s;
}

CellLabels footprint_labels(const std::string& path, const geo::CellGrid& grid, const HeatProfile& profile,
                            const LabelOptions& o) {
  const DefaultStage stage("classify");
  const FootprintOptions& fp = o.footprints;
  if (!(fp.min_share > 0 && fp.min_share <= 1)) fail(ExitCode::Usage, "", "--footprint-min-share must be in (0, 1]");
  const int open_class = fp.open_class.empty() ? -1 : profile.index_of(fp.open_class);
  if (!fp.open_class.empty() && open_class < 0)
    fail(ExitCode::Data, "", "--open-class '" + fp.open_class + "' is not a class of the " + profile.name +
                                 " profile (known: " + profile.known_classes() + ")");
  geo::DatasetPtr ds = geo::open_vector(path);
  OGRLayer* layer = o.layer.empty() ? (ds->GetLayerCount() > 0 ? ds->GetLayer(0) : nullptr)
                                    : ds->GetLayerByName(o.layer.c_str());
  if (!layer) fail(ExitCode::Data, path, o.layer.empty() ? "no vector layer" : "no layer named '" + o.layer + "'");
  const ClassSource source = class_source(*layer, path, profile, o);
  OGRSpatialReference grid_srs = geo::grid_srs(grid, "");
  geo::TransformPtr transform;
  if (const OGRSpatialReference* layer_srs = layer->GetSpatialRef()) {
    OGRSpatialReference src(*layer_srs);
    src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (!src.IsSame(&grid_srs)) transform = geo::make_transform(src, grid_srs);
  }

  const size_t n = size_t(grid.rows) * grid.cols;
  const size_t k = profile.entries.size();
  std::map<size_t, std::vector<double>> classified;  // cell -> area per profile class
  std::vector<double> unclassified(n, 0.0);
  std::set<std::string> unknown;
  FootprintCounts counts;
  counts.used = true;
  OGREnvelope extent;
  bool any_inside = false;
  layer->ResetReading();
  for (geo::FeaturePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
    const std::string name = source.class_of(*f);
    const int cls = name.empty() ? -1 : profile.index_of(name);
    if (!name.empty() && cls < 0) unknown.insert(name);
    std::unique_ptr<OGRGeometry> g = areal(f->GetGeometryRef(), transform.get(), path, f->GetFID());
    if (!g) continue;
    ++(cls >= 0 ? counts.buildings : counts.buildings_without_class);
    OGREnvelope env;
    g->getEnvelope(&env);
    extent.Merge(env);
    const int c0 = std::max(0, int(std::floor((env.MinX - grid.origin_x) / grid.cell_size_m)));
    const int c1 = std::min(grid.cols - 1, int(std::floor((env.MaxX - grid.origin_x) / grid.cell_size_m)));
    const int r0 = std::max(0, int(std::floor((grid.origin_y - env.MaxY) / grid.cell_size_m)));
    const int r1 = std::min(grid.rows - 1, int(std::floor((grid.origin_y - env.MinY) / grid.cell_size_m)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        geo::clear_gdal_error();
        const std::unique_ptr<OGRGeometry> inter(g->Intersection(geo::cell_polygon(grid, r, c).get()));
        const double a = area_of(inter.get());
        if (a <= 0) continue;
        any_inside = true;
        const size_t i = size_t(r) * grid.cols + c;
        if (cls < 0) {
          unclassified[i] += a;
          continue;
        }
        auto& per = classified[i];
        if (per.empty()) per.assign(k, 0.0);
        per[size_t(cls)] += a;
      }
  }
  if (!unknown.empty()) {
    std::string list;
    for (const auto& u : unknown) list += (list.empty() ? "'" : ", '") + u + "'";
    fail(ExitCode::Data, path, "unknown class " + list + " (the " + profile.name + " profile knows: " +
                                   profile.known_classes() + "; use --class-map or --profile FILE.csv)");
  }
  if (counts.buildings == 0) fail(ExitCode::Data, path, "no footprint polygon with a class of the profile");
  if (!any_inside) fail(ExitCode::Data, path, "no footprint falls inside the image grid (check the footprints' CRS)");

  CellLabels out;
  out.cell_class.assign(n, -1);
  out.cell_area.assign(n, -1);
  out.features = counts.buildings + counts.buildings_without_class;
  const double cell_area = grid.cell_size_m * grid.cell_size_m;
  const int blocks_per_row = (grid.cols + kRegionCells - 1) / kRegionCells;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const size_t i = size_t(r) * grid.cols + c;
      out.cell_area[i] = (r / kRegionCells) * blocks_per_row + c / kRegionCells;
      const auto it = classified.find(i);
      double built = 0;
      if (it != classified.end())
        for (double a : it->second) built += a;
      if (built >= fp.min_share * cell_area - 1e-9) {
        out.cell_class[i] = graded_class(it->second, profile);
        ++counts.building_cells;
      } else if (built > 0) {
        ++counts.dropped_small_share;
      } else if (unclassified[i] > 0) {
        ++counts.dropped_unclassified;
      } else {
        const double x = grid.origin_x + (c + 0.5) * grid.cell_size_m, y = grid.origin_y - (r + 0.5) * grid.cell_size_m;
        const bool inside = x >= extent.MinX && x <= extent.MaxX && y >= extent.MinY && y <= extent.MaxY;
        if (!inside) {
          ++counts.outside_extent;
        } else if (open_class >= 0) {
          out.cell_class[i] = open_class;
          ++counts.open_cells;
        } else {
          ++counts.empty_cells;
        }
      }
    }
  for (size_t i = 0; i < n; ++i)
    if (out.cell_class[i] < 0) out.cell_area[i] = -1;
  out.footprints = counts;
  log_info(path + ": " + counts.summary());
  return out;
}

}  // namespace heatcover::classify
