// libFuzzer target: plan --covered track reading (pipeline/CoveredCells mark_covered) on a
// small fixed grid, fed through GDAL's /vsimem/ as a GPX, KML or GeoJSON file (the first
// byte picks the extension). Any bytes must mark cells or throw heatcover::Error.
#include <cpl_vsi.h>
#include <ogr_spatialref.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "pipeline/CoveredCells.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool init = (heatcover::geo::init_gdal(), true);
  (void)init;
  if (size < 1) return 0;
  static const char* ext[] = {".gpx", ".kml", ".geojson", ".csv"};
  const std::string path = std::string("/vsimem/fuzz-track") + ext[data[0] % 4];
  VSILFILE* f = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data + 1), vsi_l_offset(size - 1), FALSE);
  if (!f) return 0;
  VSIFCloseL(f);
  static const heatcover::geo::CellGrid grid = [] {
    heatcover::geo::CellGrid g;
    OGRSpatialReference s;
    s.importFromEPSG(32618);
    char* wkt = nullptr;
    s.exportToWkt(&wkt);
    g.crs_wkt = wkt;
    CPLFree(wkt);
    g.origin_x = 792988, g.origin_y = 2050382, g.cell_size_m = 40, g.rows = 20, g.cols = 20;
    return g;
  }();
  std::vector<uint8_t> covered;
  try {
    heatcover::pipeline::CoverageReadOptions o;
    const auto r = heatcover::pipeline::mark_covered(path, grid, o, covered);
    if (r.cells < 0 || r.cells > grid.cell_count()) std::abort();
  } catch (const heatcover::Error&) {
  }
  VSIUnlink(path.c_str());
  return 0;
}
