#include "geo/PixelSampling.hpp"

#include <gdal_alg.h>

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::geo {

PixelSampling plan_sampling(GDALDataset& ds, const OGRSpatialReference& image_srs,
                            const OGRSpatialReference& grid_srs, const CellGrid& grid,
                            const std::string& path) {
  PixelSampling s;
  s.same_crs = image_srs.IsSame(&grid_srs) != 0;
  double gt[6];
  ds.GetGeoTransform(gt);
  if (s.same_crs) {
    s.native_x = grid.cell_size_m / std::fabs(gt[1]);
    s.native_y = grid.cell_size_m / std::fabs(gt[5]);
  } else {
    char* wkt = nullptr;
    grid_srs.exportToWkt(&wkt);
    const char* opts[] = {nullptr, nullptr};
    std::string dst = std::string("DST_SRS=") + (wkt ? wkt : "");
    CPLFree(wkt);
    opts[0] = dst.c_str();
    clear_gdal_error();
    void* tr = GDALCreateGenImgProjTransformer2(GDALDataset::ToHandle(&ds), nullptr,
                                                const_cast<char**>(opts));
    if (!tr)
      fail(ExitCode::Crs, path, "cannot build the transformation to the grid CRS (" +
                                           last_gdal_error() + ")");
    double out_gt[6];
    int px = 0, ln = 0;
    const CPLErr err = GDALSuggestedWarpOutput(GDALDataset::ToHandle(&ds), GDALGenImgProjTransform,
                                               tr, out_gt, &px, &ln);
    GDALDestroyGenImgProjTransformer(tr);
    if (err != CE_None || !(out_gt[1] > 0))
      fail(ExitCode::Crs, path, "cannot reproject the image footprint to the grid CRS (" +
                                           last_gdal_error() + ")");
    s.native_x = s.native_y = grid.cell_size_m / out_gt[1];
  }
  const double native = std::max(s.native_x, s.native_y);
  s.ppc = static_cast<int>(std::lround(native));
  s.ppc = std::clamp(s.ppc, 1, kMaxPixelsPerCell);
  return s;
}

}  // namespace heatcover::geo
