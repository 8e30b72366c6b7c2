#include "geo/Georef.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace heatcover::geo {

Georef checked_georef(GDALDataset& ds, const std::string& path) {
  if (ds.GetRasterXSize() <= 0 || ds.GetRasterYSize() <= 0 || ds.GetRasterCount() <= 0)
    fail(ExitCode::Data, path, "empty raster (no pixels or no bands)");
  Georef g;
  if (ds.GetGeoTransform(g.gt.data()) != CE_None) {
    const bool gcps = ds.GetGCPCount() > 0;
    fail(ExitCode::Data, path,
         gcps ? "georeferenced by GCPs only; make it north-up first (gdalwarp in.tif out.tif)"
              : "no georeferencing (no geotransform); georeference it first (e.g. in QGIS or gdal_translate -a_ullr -a_srs)");
  }
  for (double v : g.gt)
    if (!std::isfinite(v)) fail(ExitCode::Data, path, "geotransform has non-finite values");
  if (g.gt[2] != 0.0 || g.gt[4] != 0.0)
    fail(ExitCode::Data, path,
         "rotated geotransform is not supported; make it north-up first (gdalwarp in.tif out.tif)");
  if (g.gt[5] >= 0.0)
    fail(ExitCode::Data, path,
         "south-up geotransform (positive pixel height) is not supported; make it north-up first (gdalwarp in.tif out.tif)");
  if (g.gt[1] <= 0.0)
    fail(ExitCode::Data, path, "geotransform has a non-positive pixel width");
  const OGRSpatialReference* srs = ds.GetSpatialRef();
  if (!srs || srs->IsEmpty())
    fail(ExitCode::Data, path, "no CRS; assign one first (gdal_edit.py -a_srs EPSG:xxxx)");
  g.srs = *srs;
  g.srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (!g.srs.IsProjected() && !g.srs.IsGeographic())
    fail(ExitCode::Crs, path, "CRS is neither projected nor geographic");
  return g;
}

}  // namespace heatcover::geo
