#include "classify/LandCover.hpp"

#include <gdal_utils.h>
#include <gdalwarper.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <set>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {

constexpr int kWarpNoData = INT_MIN + 1;

struct WarpOptionsDeleter {
  void operator()(GDALWarpAppOptions* o) const noexcept { GDALWarpAppOptionsFree(o); }
};

// Full precision, so the warp's bounds are the grid's bounds exactly.
std::string exact(double v) { return CPLSPrintf("%.17g", v); }

int choose_samples_per_cell(GDALDataset* src, const geo::CellGrid& grid, const std::string& path) {
  // The land-cover pixel size in grid units, from GDAL's suggestion for the warp.
  void* tr = GDALCreateGenImgProjTransformer2(GDALDataset::ToHandle(src), nullptr,
                                              CPLStringList().AddNameValue("DST_SRS", grid.crs_wkt.c_str()).List());
  if (!tr) fail(ExitCode::Crs, path, "cannot transform the land-cover raster to the grid CRS: " + geo::last_gdal_error());
  double gt[6];
  int px = 0, ln = 0;
  const CPLErr err = GDALSuggestedWarpOutput(GDALDataset::ToHandle(src), GDALGenImgProjTransform, tr, gt, &px, &ln);
  GDALDestroyGenImgProjTransformer(tr);
  if (err != CE_None) fail(ExitCode::Crs, path, "cannot warp the land-cover raster: " + geo::last_gdal_error());
  const double pixel = std::fabs(gt[1]);
  if (!(pixel > 0)) return 4;
  return std::clamp(int(std::ceil(grid.cell_size_m / pixel - 1e-6)), 1, 16);
}

}  // namespace

Reduce parse_reduce(const std::string& text) {
  const ScopedStage stage("classify");
  if (text == "majority") return Reduce::Majority;
  if (text == "mean") return Reduce::Mean;
  if (text == "max") return Reduce::Max;
  fail(ExitCode::Usage, "", "--reduce must be majority, mean or max, not '" + text + "'");
}

const char* reduce_name(Reduce r) {
  switch (r) {
    case Reduce::Majority: return "majority";
    case Reduce::Mean: return "mean";
    case Reduce::Max: return "max";
  }
  return "?";
}

geo::HeatRaster heat_from_landcover(const std::string& path, const geo::CellGrid& grid,
                                    const LandCoverTable& table, const LandCoverOptions& o,
                                    const ProgressFn& progress) {
  const DefaultStage stage("classify");
  geo::DatasetPtr src = geo::open_raster(path);
  if (src->GetRasterCount() < 1) fail(ExitCode::Data, path, "the land-cover raster has no band");
  double sgt[6];
  if (src->GetGeoTransform(sgt) != CE_None || !src->GetSpatialRef())
    fail(ExitCode::Data, path, "the land-cover raster has no georeferencing");
  const GDALDataType type = src->GetRasterBand(1)->GetRasterDataType();
  if (GDALDataTypeIsFloating(type) || GDALDataTypeIsComplex(type))
    fail(ExitCode::Data, path,
         std::string("land-cover codes must be integers, band 1 is ") + GDALGetDataTypeName(type));

  const int k = o.samples_per_cell > 0 ? o.samples_per_cell : choose_samples_per_cell(src.get(), grid, path);
  const int width = grid.cols * k, height = grid.rows * k;
  const double x1 = grid.origin_x + grid.cols * grid.cell_size_m;
  const double y0 = grid.origin_y - grid.rows * grid.cell_size_m;
  CPLStringList args;
  for (const std::string& a :
       {std::string("-of"), std::string("VRT"), std::string("-r"), std::string("near"),
        std::string("-ot"), std::string("Int32"), std::string("-dstnodata"), std::to_string(kWarpNoData),
        std::string("-t_srs"), grid.crs_wkt, std::string("-te"), exact(grid.origin_x), exact(y0),
        exact(x1), exact(grid.origin_y), std::string("-ts"), std::to_string(width),
        std::to_string(height)})
    args.AddString(a.c_str());
  std::unique_ptr<GDALWarpAppOptions, WarpOptionsDeleter> wo(GDALWarpAppOptionsNew(args.List(), nullptr));
  if (!wo) fail(ExitCode::Internal, path, "bad warp options: " + geo::last_gdal_error());
  // Only band 1 holds the codes: a multi-band raster is cut to band 1 first (a VRT).
  geo::DatasetPtr band1;
  if (src->GetRasterCount() > 1) {
    CPLStringList targs;
    for (const char* a : {"-of", "VRT", "-b", "1"}) targs.AddString(a);
    GDALTranslateOptions* to = GDALTranslateOptionsNew(targs.List(), nullptr);
    band1.reset(GDALDataset::FromHandle(GDALTranslate("", GDALDataset::ToHandle(src.get()), to, nullptr)));
    GDALTranslateOptionsFree(to);
    if (!band1) fail(ExitCode::Input, path, "cannot read band 1: " + geo::last_gdal_error());
  }
  GDALDatasetH in[] = {GDALDataset::ToHandle(band1 ? band1.get() : src.get())};
  geo::clear_gdal_error();
  int usage_error = 0;
  geo::DatasetPtr warped(GDALDataset::FromHandle(GDALWarp("", nullptr, 1, in, wo.get(), &usage_error)));
  if (!warped)
    fail(ExitCode::Crs, path, "cannot warp the land-cover raster onto the cell grid: " + geo::last_gdal_error());

  geo::HeatRaster h;
  h.grid = grid;
  const size_t n = size_t(grid.rows) * grid.cols;
  h.heat.assign(n, geo::kHeatNoData);
  h.class_index.assign(n, geo::kClassNoData);
  for (const auto& c : table.classes) h.class_names.push_back(c.name);

  GDALRasterBand* band = warped->GetRasterBand(1);
  std::vector<int32_t> buf(size_t(width) * k);
  std::map<int, long long> unknown;
  std::vector<int> count(table.classes.size());
  for (int r = 0; r < grid.rows; ++r) {
    report_progress(progress, double(r) / grid.rows, "land cover");
    geo::clear_gdal_error();
    if (band->RasterIO(GF_Read, 0, r * k, width, k, buf.data(), width, k, GDT_Int32, 0, 0, nullptr) != CE_None)
      fail(ExitCode::Input, path, "cannot read the land-cover raster: " + geo::last_gdal_error());
    for (int c = 0; c < grid.cols; ++c) {
      std::fill(count.begin(), count.end(), 0);
      int valid = 0;
      double heat_sum = 0;
      for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x) {
          const int code = buf[size_t(y) * width + size_t(c) * k + x];
          if (code == kWarpNoData) continue;
          const int idx = table.index_of(code);
          if (idx < 0) {
            ++unknown[code];
            continue;
          }
          ++count[size_t(idx)];
          ++valid;
          heat_sum += table.classes[size_t(idx)].heat;
        }
      if (valid == 0 || double(valid) / (k * k) < o.min_valid_fraction) continue;
      // Majority class; ties go to the higher heat (the more cautious reading), then the
      // earlier table row.
      int best = -1;
      for (size_t i = 0; i < count.size(); ++i) {
        if (!count[i]) continue;
        if (best < 0 || count[i] > count[size_t(best)] ||
            (count[i] == count[size_t(best)] && table.classes[i].heat > table.classes[size_t(best)].heat))
          best = int(i);
      }
      int cls = best;
      double heat = table.classes[size_t(best)].heat;
      if (o.reduce == Reduce::Mean) {
        heat = heat_sum / valid;
      } else if (o.reduce == Reduce::Max) {
        int top = -1;
        for (size_t i = 0; i < count.size(); ++i) {
          if (!count[i]) continue;
          if (top < 0 || table.classes[i].heat > table.classes[size_t(top)].heat ||
              (table.classes[i].heat == table.classes[size_t(top)].heat && count[i] > count[size_t(top)]))
            top = int(i);
        }
        cls = top;
        heat = table.classes[size_t(top)].heat;
      }
      const size_t i = size_t(r) * grid.cols + c;
      h.heat[i] = static_cast<float>(std::clamp(heat, 0.0, 1.0));
      h.class_index[i] = static_cast<uint8_t>(cls);
    }
  }
  if (!unknown.empty()) {
    std::string list;
    int shown = 0;
    for (const auto& [code, pixels] : unknown) {
      if (shown++ == 8) {
        list += ", ...";
        break;
      }
      list += (list.empty() ? "" : ", ") + std::to_string(code) + " (" + std::to_string(pixels) + " samples)";
    }
    fail(ExitCode::Data, path,
         "land-cover codes not in the table " + table.name + ": " + list + "; known codes: " + table.known_codes() +
             " (declare no-data on the raster, or add the codes to a --table FILE.csv)");
  }
  report_progress(progress, 1.0, "land cover");
  return h;
}

}  // namespace heatcover::classify
