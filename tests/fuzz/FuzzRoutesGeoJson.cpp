// libFuzzer target: routes.geojson reading (export/RoutesGeoJson read_routes_geojson), fed
// through GDAL's /vsimem/ so no disk is touched. Any bytes must give a document or throw
// heatcover::Error.
#include <cpl_vsi.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.hpp"
#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool init = (heatcover::geo::init_gdal(), true);
  (void)init;
  const char* path = "/vsimem/fuzz-routes.geojson";
  VSILFILE* f = VSIFileFromMemBuffer(path, const_cast<GByte*>(data), vsi_l_offset(size), FALSE);
  if (!f) return 0;
  VSIFCloseL(f);
  try {
    const auto doc = heatcover::out::read_routes_geojson(path);
    for (const auto& u : doc.uavs)
      for (const auto& p : u.points)
        if (std::isnan(p.lon) || std::isnan(p.lat)) std::abort();  // NaN coordinates must be refused
  } catch (const heatcover::Error&) {
  }
  VSIUnlink(path);
  return 0;
}
