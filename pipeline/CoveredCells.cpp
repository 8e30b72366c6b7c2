#include "pipeline/CoveredCells.hpp"

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <ogr_geometry.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "core/Units.hpp"
#include "export/RoutesGeoJson.hpp"
#include "export/Sqlite.hpp"
#include "geo/CellLayer.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"
#include "pipeline/VectorInput.hpp"

namespace heatcover::pipeline {
namespace fs = std::filesystem;
namespace {

bool file_exists(const std::string& p) {
  VSIStatBufL st;
  return !p.empty() && VSIStatL(p.c_str(), &st) == 0;
}

std::string head_of(const std::string& path, size_t n) {
  VSILFILE* f = VSIFOpenL(path.c_str(), "rb");
  if (!f) return {};
  std::string buf(n, '\0');
  buf.resize(VSIFReadL(buf.data(), 1, n, f));
  VSIFCloseL(f);
  return buf;
}

bool is_sqlite(const std::string& path) {
  const std::string head = head_of(path, 16);
  return head.size() == 16 && std::memcmp(head.data(), "SQLite format 3", 16) == 0;
}

bool is_heatcover_record(const std::string& path) {
  if (!is_sqlite(path)) return false;
  const ScopedPath file(path);  // the record: out::prepare() names it
  out::SqliteDb db = out::open_sqlite_readonly(path);
  auto st = out::prepare(db.get(), "SELECT COUNT(*) FROM sqlite_master WHERE name IN ('heatcover_meta', 'mission', 'waypoint')");
  return sqlite3_step(st.get()) == SQLITE_ROW && sqlite3_column_int(st.get(), 0) == 3;
}

bool is_routes_geojson(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext != ".geojson" && ext != ".json") return false;
  return head_of(path, size_t(64) << 20).find("\"heatcover_routes\"") != std::string::npos;
}

std::string fmt_cell_size(double m) {
  char b[64];
  std::snprintf(b, sizeof b, "%g m", m);
  return b;
}

// A planned waypoint (launch or cover) of a record or routes file.
struct PlannedCell {
  long long mission = 0;
  int row = 0, col = 0;
  double lon = 0, lat = 0;
};

// Every planned cell must lie, by its lon/lat, in the cell its row/col names on this grid:
// otherwise the file was planned on another grid (CRS, cell size or origin).
void check_same_grid(const std::vector<PlannedCell>& cells, const geo::CellGrid& grid, const std::string& what,
                     const std::string& path) {
  if (cells.empty()) return;
  geo::TransformPtr to_grid = geo::make_transform(geo::wgs84(), geo::grid_srs(grid, path));
  for (const auto& c : cells) {
    double x = c.lon, y = c.lat;
    const bool ok = to_grid->Transform(1, &x, &y);
    const auto cell = ok ? grid.cell_at(x, y) : std::nullopt;
    if (!cell || (*cell)[0] != c.row || (*cell)[1] != c.col) {
      char b[400];
      std::snprintf(b, sizeof b,
                    "%s is from another grid: its cell row %d col %d at %.7f,%.7f is %s of the heat raster "
                    "(plan on the raster the %s was planned on)",
                    what.c_str(), c.row, c.col, c.lon, c.lat,
                    cell ? ("cell row " + std::to_string((*cell)[0]) + " col " + std::to_string((*cell)[1])).c_str()
                         : "outside the grid",
                    what.c_str());
      fail(ExitCode::Data, path, b);
    }
  }
}

void add_pass(std::vector<uint16_t>* passes, size_t i) {
  if (passes && i < passes->size() && (*passes)[i] < UINT16_MAX) ++(*passes)[i];
}

long mark(const std::vector<PlannedCell>& cells, const geo::CellGrid& grid, std::vector<uint8_t>& covered,
          std::vector<uint16_t>* passes) {
  std::vector<uint8_t> mine(covered.size(), 0);
  for (const auto& c : cells)
    if (c.row >= 0 && c.col >= 0 && c.row < grid.rows && c.col < grid.cols) {
      mine[size_t(c.row) * grid.cols + c.col] = 1;
      add_pass(passes, size_t(c.row) * grid.cols + c.col);
    }
  long n = 0;
  for (size_t i = 0; i < mine.size(); ++i)
    if (mine[i]) ++n, covered[i] = 1;
  return n;
}

long from_record(const CoveredSource& s, const geo::CellGrid& grid, std::vector<uint8_t>& covered,
                 std::vector<uint16_t>* passes) {
  const std::string& path = s.path;
  const ScopedPath file(path);  // the record: out::prepare() names it
  out::SqliteDb db = out::open_sqlite_readonly(path);
  std::vector<long long> ids;
  {
    auto st = out::prepare(db.get(), "SELECT id, grid_crs_wkt, cell_size_m FROM mission ORDER BY id");
    OGRSpatialReference mine = geo::grid_srs(grid, path);
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      const long long id = sqlite3_column_int64(st.get(), 0);
      if (!s.mission_ids.empty() && std::find(s.mission_ids.begin(), s.mission_ids.end(), id) == s.mission_ids.end())
        continue;
      ids.push_back(id);
      const std::string wkt = out::column_text(st.get(), 1);
      const double cell = sqlite3_column_double(st.get(), 2);
      if (std::fabs(cell - grid.cell_size_m) > 1e-6 * grid.cell_size_m)
        fail(ExitCode::Data, path,
             "mission " + std::to_string(id) + " is from another grid: cell size " + fmt_cell_size(cell) +
                 ", the heat raster's is " + fmt_cell_size(grid.cell_size_m));
      if (!wkt.empty()) {
        OGRSpatialReference theirs;
        const char* opts[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES", "CRITERION=EQUIVALENT_EXCEPT_AXIS_ORDER_GEOGCRS", nullptr};
        if (theirs.importFromWkt(wkt.c_str()) != OGRERR_NONE || !theirs.IsSame(&mine, opts))
          fail(ExitCode::Data, path,
               "mission " + std::to_string(id) + " is from another grid: its grid CRS (" +
                   std::string(theirs.GetName() ? theirs.GetName() : "unreadable") + ") is not the heat raster's (" +
                   std::string(mine.GetName() ? mine.GetName() : "?") + ")");
      }
    }
  }
  for (long long want : s.mission_ids)
    if (std::find(ids.begin(), ids.end(), want) == ids.end())
      fail(ExitCode::Data, path, "no mission " + std::to_string(want) + " in the record (heatcover missions " + path + " lists them)");
  if (ids.empty()) fail(ExitCode::Data, path, "the record holds no mission");
  // What a mission planned after the time a later mission resumed it from was not flown
  // (the coverage view leaves it out the same way).
  std::map<long long, double> resumed_at;
  {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db.get(), "SELECT resumes_mission, resumes_at_s FROM mission WHERE resumes_mission IS NOT NULL",
                           -1, &raw, nullptr) == SQLITE_OK) {
      out::SqliteStatement rs(raw);
      while (sqlite3_step(rs.get()) == SQLITE_ROW) {
        const long long m = sqlite3_column_int64(rs.get(), 0);
        const double at = sqlite3_column_double(rs.get(), 1);
        auto it = resumed_at.find(m);
        if (it == resumed_at.end() || at < it->second) resumed_at[m] = at;
      }
    }
  }
  std::vector<PlannedCell> cells;
  auto st = out::prepare(db.get(),
                         "SELECT mission, row, col, lon, lat, eta_s FROM waypoint WHERE kind IN ('launch', 'cover') "
                         "ORDER BY mission, uav, seq");
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    const long long m = sqlite3_column_int64(st.get(), 0);
    if (std::find(ids.begin(), ids.end(), m) == ids.end()) continue;
    const double eta = sqlite3_column_double(st.get(), 5);
    if (eta > s.until_s + 1e-9) continue;
    if (const auto r = resumed_at.find(m); r != resumed_at.end() && eta > r->second) continue;
    cells.push_back({m, sqlite3_column_int(st.get(), 1), sqlite3_column_int(st.get(), 2),
                     sqlite3_column_double(st.get(), 3), sqlite3_column_double(st.get(), 4)});
  }
  check_same_grid(cells, grid, "the record", path);
  return mark(cells, grid, covered, passes);
}

long from_routes(const CoveredSource& s, const geo::CellGrid& grid, std::vector<uint8_t>& covered,
                 std::vector<uint16_t>* passes) {
  const out::RoutesDocument doc = out::read_routes_geojson(s.path);
  if (std::fabs(doc.cell_size_m - grid.cell_size_m) > 1e-6 * grid.cell_size_m)
    fail(ExitCode::Data, s.path,
         "the routes are from another grid: cell size " + fmt_cell_size(doc.cell_size_m) + ", the heat raster's is " +
             fmt_cell_size(grid.cell_size_m));
  std::vector<PlannedCell> cells;
  for (const auto& u : doc.uavs)
    for (const auto& p : u.points)
      if ((p.kind == "launch" || p.kind == "cover") && p.eta_s <= s.until_s + 1e-9)
        cells.push_back({0, p.row, p.col, p.lon, p.lat});
  check_same_grid(cells, grid, "the routes file", s.path);
  return mark(cells, grid, covered, passes);
}

// Lines of a geometry (points are collected separately, in order).
void collect(const OGRGeometry* g, std::vector<std::unique_ptr<OGRLineString>>& lines, OGRLineString& points) {
  if (!g || g->IsEmpty()) return;
  const auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPoint) {
    points.addPoint(g->toPoint()->getX(), g->toPoint()->getY());
  } else if (t == wkbLineString || t == wkbLinearRing) {
    lines.emplace_back(g->toLineString()->clone());
  } else if (OGR_GT_IsCurve(t)) {
    std::unique_ptr<OGRGeometry> lin(g->getLinearGeometry());
    collect(lin.get(), lines, points);
  } else if (t == wkbMultiPoint || t == wkbMultiLineString || t == wkbGeometryCollection || t == wkbMultiCurve) {
    for (const OGRGeometry* part : *g->toGeometryCollection()) collect(part, lines, points);
  } else {
    fail(ExitCode::Data, "", "", std::string("a flown track must be lines or points, found a ") + g->getGeometryName());
  }
}

long from_track(const CoveredSource& s, const geo::CellGrid& grid, double footprint_m, 
                std::vector<uint8_t>& covered, std::vector<uint16_t>* passes) {
  geo::DatasetPtr ds = open_vector_input(s.path);
  OGRSpatialReference grid_srs = geo::grid_srs(grid, s.path);
  std::vector<std::unique_ptr<OGRLineString>> lines;
  // GPX files carry each track twice (tracks and track_points): points count only in
  // layers of points, joined in file order, and only when no layer has lines.
  std::vector<std::unique_ptr<OGRLineString>> point_tracks;
  for (OGRLayer* layer : ds->GetLayers()) {
    const OGRSpatialReference* ls = layer->GetSpatialRef();
    OGRSpatialReference srs = ls ? *ls : geo::wgs84();
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    geo::TransformPtr to_grid = geo::make_transform(srs, grid_srs);
    auto points = std::make_unique<OGRLineString>();
    std::vector<std::unique_ptr<OGRLineString>> layer_lines;
    layer->ResetReading();
    for (auto& f : *layer) {
      try {
        collect(f->GetGeometryRef(), layer_lines, *points);
      } catch (const Error& e) {
        fail(ExitCode::Data, s.path, "feature " + std::to_string(f->GetFID()) + ": " + e.message());
      }
    }
    auto to_grid_line = [&](OGRLineString& l) {
      for (int i = 0; i < l.getNumPoints(); ++i) {
        double x = l.getX(i), y = l.getY(i);
        if (!std::isfinite(x) || !std::isfinite(y) || !to_grid->Transform(1, &x, &y))
          fail(ExitCode::Crs, s.path, "cannot transform a track point to the grid CRS");
        l.setPoint(i, x, y);
      }
    };
    for (auto& l : layer_lines) {
      to_grid_line(*l);
      lines.push_back(std::move(l));
    }
    if (points->getNumPoints() > 0) {
      to_grid_line(*points);
      point_tracks.push_back(std::move(points));
    }
  }
  if (lines.empty()) lines = std::move(point_tracks);
  size_t n_points = 0;
  for (const auto& l : lines) n_points += size_t(l->getNumPoints());
  if (n_points == 0)
    fail(ExitCode::Data, s.path,
         "no track found: expected lines (GPX track, KML LineString) or points (a CSV needs lon and lat columns)");
  std::vector<uint8_t> mine(covered.size(), 0);
  for (const auto& l : lines) mark_cells_near_line(*l, grid, footprint_m, mine);
  long n = 0;
  for (size_t i = 0; i < mine.size(); ++i)
    if (mine[i]) ++n, covered[i] = 1, add_pass(passes, i);
  return n;
}

}  // namespace

CoveredSource parse_covered_source(const std::string& text) {
  CoveredSource s;
  s.text = text;
  std::string rest = text;
  if (rest.empty()) fail(ExitCode::Usage, "", "--covered needs a file");
  if (!file_exists(rest)) {
    const size_t at = rest.rfind('@');
    if (at != std::string::npos && at > 0) {
      const std::string t = rest.substr(at + 1);
      try {
        s.until_s = parse_duration_s(t, "covered");
      } catch (const Error&) {
        fail(ExitCode::Usage, "", "--covered '" + text + "': '" + t + "' after @ is not a time (e.g. @12min)");
      }
      if (!(s.until_s >= 0)) fail(ExitCode::Usage, "", "--covered '" + text + "': the time after @ must not be negative");
      rest = rest.substr(0, at);
    }
  }
  if (!file_exists(rest)) {
    const size_t colon = rest.rfind(':');
    if (colon != std::string::npos && colon > 0 && file_exists(rest.substr(0, colon))) {
      std::stringstream ids(rest.substr(colon + 1));
      std::string item;
      while (std::getline(ids, item, ',')) {
        item = trim(item);
        char* end = nullptr;
        const long long id = std::strtoll(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || id < 1)
          fail(ExitCode::Usage, "", "--covered '" + text + "': mission ids after ':' must be whole numbers >= 1, like RECORD.gpkg:1,3");
        s.mission_ids.push_back(id);
      }
      if (s.mission_ids.empty()) fail(ExitCode::Usage, "", "--covered '" + text + "': no mission id after ':'");
      rest = rest.substr(0, colon);
    }
  }
  s.path = rest;
  return s;
}

void mark_cells_near_line(const OGRLineString& line, const geo::CellGrid& grid, double footprint_m,
                          std::vector<uint8_t>& covered) {
  const double half = (footprint_m > 0 ? footprint_m : grid.cell_size_m) / 2;
  const double s = grid.cell_size_m;
  const int n = line.getNumPoints();
  for (int i = 0; i < std::max(1, n - 1) && n > 0; ++i) {
    const int j = std::min(i + 1, n - 1);
    const double x0 = line.getX(i), y0 = line.getY(i), x1 = line.getX(j), y1 = line.getY(j);
    // Cells whose square may come within `half` of the segment.
    const int c0 = std::max(0, int(std::floor((std::min(x0, x1) - half - grid.origin_x) / s)));
    const int c1 = std::min(grid.cols - 1, int(std::floor((std::max(x0, x1) + half - grid.origin_x) / s)));
    const int r0 = std::max(0, int(std::floor((grid.origin_y - std::max(y0, y1) - half) / s)));
    const int r1 = std::min(grid.rows - 1, int(std::floor((grid.origin_y - std::min(y0, y1) + half) / s)));
    if (c0 > c1 || r0 > r1) continue;
    std::unique_ptr<OGRGeometry> seg;
    if (i == j) seg = std::make_unique<OGRPoint>(x0, y0);
    else {
      auto l = std::make_unique<OGRLineString>();
      l->addPoint(x0, y0);
      l->addPoint(x1, y1);
      seg = std::move(l);
    }
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        uint8_t& flag = covered[size_t(r) * grid.cols + c];
        if (flag) continue;
        const auto poly = geo::cell_polygon(grid, r, c);
        if (poly->Distance(seg.get()) < half) flag = 1;
      }
  }
}

CoveredFromSource mark_covered(const std::string& text, const geo::CellGrid& grid, const CoverageReadOptions& o,
                               std::vector<uint8_t>& covered) {
  geo::init_gdal();
  const DefaultStage stage("plan");
  const CoveredSource s = parse_covered_source(text);
  if (covered.size() != size_t(grid.rows) * grid.cols) covered.assign(size_t(grid.rows) * grid.cols, 0);
  if (!file_exists(s.path)) fail(ExitCode::Input, s.path, "no such file (--covered)");
  std::error_code ec;
  if (fs::is_directory(s.path, ec)) fail(ExitCode::Input, s.path, "is a directory, not a --covered source");
  CoveredFromSource r;
  r.source = text;
  if (is_heatcover_record(s.path)) {
    r.kind = "record";
    r.cells = from_record(s, grid, covered, o.passes);
    return r;
  }
  if (!s.mission_ids.empty())
    fail(ExitCode::Usage, s.path, "mission ids (':ID') apply to a mission record only; this is not one");
  if (is_routes_geojson(s.path)) {
    r.kind = "routes";
    r.cells = from_routes(s, grid, covered, o.passes);
    return r;
  }
  if (std::isfinite(s.until_s))
    fail(ExitCode::Usage, s.path, "a time ('@T') applies to a mission record or routes file only; a flown track is what was flown");
  r.kind = "track";
  r.cells = from_track(s, grid, o.footprint_m, covered, o.passes);
  return r;
}

}  // namespace heatcover::pipeline
