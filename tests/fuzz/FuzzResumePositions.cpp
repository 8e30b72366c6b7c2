// libFuzzer target: plan --resume positions reading (pipeline/ResumePositions
// read_positions), fed through GDAL's /vsimem/ as GeoJSON. Any bytes must give positions
// (unique uav numbers >= 1, positive endurance_left, finite lon/lat) or throw heatcover::Error.
#include <cpl_vsi.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "pipeline/ResumePositions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool init = (heatcover::geo::init_gdal(), true);
  (void)init;
  const char* path = "/vsimem/fuzz-positions.geojson";
  VSILFILE* f = VSIFileFromMemBuffer(path, const_cast<GByte*>(data), vsi_l_offset(size), FALSE);
  if (!f) return 0;
  VSIFCloseL(f);
  try {
    const auto p = heatcover::pipeline::read_positions(path);
    std::set<int> seen;
    for (const auto& u : p.uavs) {
      if (u.uav < 1 || !seen.insert(u.uav).second) std::abort();
      if (!std::isfinite(u.lon) || !std::isfinite(u.lat)) std::abort();
      if (u.endurance_left && !(u.endurance_left->value > 0)) std::abort();
    }
  } catch (const heatcover::Error&) {
  }
  VSIUnlink(path);
  return 0;
}
