#include "geo/GridCrs.hpp"
#include "geo/HeatRaster.hpp"

#include <cpl_string.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <algorithm>

#include "core/AtomicOutput.hpp"
#include "geo/StagedWrite.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Version.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::geo {
namespace {
std::vector<std::string> class_names_of(GDALRasterBand* cls) {
  std::vector<std::string> names;
  if (char** c = cls->GetCategoryNames())
    for (int i = 0; c[i]; ++i) names.emplace_back(c[i]);
  if (names.empty())
    for (int i = 0; i < 255; ++i) {
      const char* n = cls->GetMetadataItem(("CLASS_" + std::to_string(i)).c_str());
      if (!n) break;
      names.emplace_back(n);
    }
  return names;
}

std::vector<std::string> mosaic_class_names(GDALDataset& ds) {
  GDALDriver* drv = ds.GetDriver();
  if (!drv || std::string(drv->GetDescription()) != "VRT") return {};
  const CPLStringList files(ds.GetFileList(), TRUE);
  std::string first;
  if (files.size() > 1) first = files[1];
  if (first.empty()) return {};
  DatasetPtr src(GDALDataset::Open(first.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!src || src->GetRasterCount() < 2) return {};
  return class_names_of(src->GetRasterBand(2));
}

}  // namespace

std::optional<std::array<int, 2>> CellGrid::cell_at(double x, double y) const {
  const double c = std::floor((x - origin_x) / cell_size_m);
  const double r = std::floor((origin_y - y) / cell_size_m);
  if (r < 0 || c < 0 || r >= rows || c >= cols) return std::nullopt;
  return std::array<int, 2>{int(r), int(c)};
}

HeatRaster read_heat_raster(const std::string& path, const HeatReadOptions& /*options*/) {
  const DefaultStage stage("plan");
  DatasetPtr ds = open_raster(path);
  const int cols = ds->GetRasterXSize(), rows = ds->GetRasterYSize();
  if (rows <= 0 || cols <= 0 || ds->GetRasterCount() < 1)
    fail(ExitCode::Data, path, "empty heat raster");
  if (static_cast<long long>(rows) * cols > 100'000'000LL)
    fail(ExitCode::Data, path, "heat raster too large (" + std::to_string(cols) + " x " +
                                          std::to_string(rows) + " cells; limit 1e8)");
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None)
    fail(ExitCode::Data, path, "no georeferencing (geotransform)");
  if (gt[2] != 0 || gt[4] != 0)
    fail(ExitCode::Data, path, "rotated geotransform; warp it north-up first (gdalwarp)");
  if (gt[5] >= 0) fail(ExitCode::Data, path, "south-up geotransform; warp it north-up first");
  if (std::fabs(gt[1] + gt[5]) > 1e-6 * std::fabs(gt[1]))
    fail(ExitCode::Data, path,
         "pixels are not square (" + std::to_string(gt[1]) + " x " + std::to_string(-gt[5]) +
             "); one pixel must be one square cell");
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (!srs || srs->IsEmpty()) fail(ExitCode::Crs, path, "no CRS");
  if (!srs->IsProjected())
    fail(ExitCode::Crs, path,
         "CRS is not projected; heat rasters must be on a metric cell grid (use heatcover classify, "
         "or gdalwarp -t_srs to a UTM zone)");
  if (std::fabs(srs->GetLinearUnits() - 1.0) > 1e-9)
    fail(ExitCode::Crs, path, "CRS units are not metres");

  HeatRaster h;
  char* wkt = nullptr;
  const char* wkt_opts[] = {"FORMAT=WKT2_2019", nullptr};
  srs->exportToWkt(&wkt, wkt_opts);
  h.grid.crs_wkt = wkt ? wkt : "";
  CPLFree(wkt);
  h.grid.origin_x = gt[0];
  h.grid.origin_y = gt[3];
  h.grid.cell_size_m = gt[1];
  h.grid.rows = rows;
  h.grid.cols = cols;

  GDALRasterBand* band = ds->GetRasterBand(1);
  h.heat.assign(size_t(rows) * cols, kHeatNoData);
  clear_gdal_error();
  if (band->RasterIO(GF_Read, 0, 0, cols, rows, h.heat.data(), cols, rows, GDT_Float32, 0, 0,
                     nullptr) != CE_None)
    fail(ExitCode::Input, path, "cannot read band 1: " + last_gdal_error());
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  long long valid = 0;
  for (float& v : h.heat) {
    if (has_nodata && (v == static_cast<float>(nodata) || (std::isnan(nodata) && std::isnan(v)))) {
      v = kHeatNoData;
      continue;
    }
    if (std::isnan(v))
      fail(ExitCode::Data, path, "heat contains NaN without a NaN no-data value");
    if (v < 0.0f || v > 1.0f)
      fail(ExitCode::Data, path,
           "heat value " + std::to_string(v) + " outside [0, 1] (no-data must be declared)");
    ++valid;
  }
  if (valid == 0) fail(ExitCode::Data, path, "every cell is no-data");

  if (ds->GetRasterCount() >= 2) {
    GDALRasterBand* cls = ds->GetRasterBand(2);
    // Read as Float32: the band's no-data (-1 in the files classify writes, since a
    // GeoTIFF has one no-data value for all bands) must not wrap into a valid class.
    std::vector<float> values(size_t(rows) * cols, -1.0f);
    if (cls->RasterIO(GF_Read, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float32, 0, 0,
                      nullptr) != CE_None)
      fail(ExitCode::Input, path, "cannot read band 2: " + last_gdal_error());
    int cls_has_nodata = 0;
    const double cls_nodata = cls->GetNoDataValue(&cls_has_nodata);
    h.class_index.assign(values.size(), kClassNoData);
    for (size_t i = 0; i < values.size(); ++i) {
      const float v = values[i];
      if (std::isnan(v) || v < 0 || v >= kClassNoData || (cls_has_nodata && v == float(cls_nodata)))
        continue;
      h.class_index[i] = static_cast<uint8_t>(std::lround(v));
    }
    if (char** names = cls->GetCategoryNames())
      for (int i = 0; names[i]; ++i) h.class_names.emplace_back(names[i]);
    // Category names need a .aux.xml side file in GeoTIFF; the names are also kept inside
    // the file as band metadata CLASS_<i>=<name> (GDAL_METADATA tag).
    if (h.class_names.empty())
      for (int i = 0; i < 255; ++i) {
        const char* n = cls->GetMetadataItem(("CLASS_" + std::to_string(i)).c_str());
        if (!n) break;
        h.class_names.emplace_back(n);
      }
    // A mosaic of heat shards (gdalbuildvrt, README "Sharded runs") keeps neither category
    // names nor band metadata: the names come from its first source, a heat.tif.
    if (h.class_names.empty()) h.class_names = mosaic_class_names(*ds);
  }
  return h;
}

void write_heat_raster(const HeatRaster& h, const std::string& path, const HeatWriteOptions& options) {
  const DefaultStage stage("classify");
  init_gdal();
  const CellGrid& g = h.grid;
  if (h.heat.size() != size_t(g.rows) * g.cols)
    fail(ExitCode::Internal, path, "heat size does not match the grid");
  AtomicOutput out(path, options.overwrite);
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!drv) fail(ExitCode::Internal, path, "GDAL has no GTiff driver");
  const bool with_classes = !h.class_index.empty();
  const bool with_confidence = with_classes && h.confidence.size() == h.heat.size();
  const bool with_novelty = with_confidence && h.novelty.size() == h.heat.size();
  const int bands = with_novelty ? 4 : with_confidence ? 3 : with_classes ? 2 : 1;

  CPLStringList co;
  for (const auto& kv : options.creation_options) co.AddString(kv.c_str());
  // GDAL streams only uncompressed TIFF, so stdout gets no default compression.
  if (!co.FetchNameValue("COMPRESS") && !out.is_stdout()) co.SetNameValue("COMPRESS", "DEFLATE");
  // A GeoTIFF has one data type for all its bands, so the class band is Float32 too,
  // holding integral class indices (README "heat.tif" explains this).
  DatasetPtr mem;
  GDALDriver* mem_drv = GetGDALDriverManager()->GetDriverByName("MEM");
  mem.reset(mem_drv->Create("", g.cols, g.rows, bands, GDT_Float32, nullptr));
  auto gt = g.geotransform();
  mem->SetGeoTransform(gt.data());
  const OGRSpatialReference srs = grid_srs(g, path);
  mem->SetSpatialRef(&srs);
  mem->SetMetadataItem("TIFFTAG_SOFTWARE", ("heatcover " + version_string()).c_str());
  GDALRasterBand* b1 = mem->GetRasterBand(1);
  b1->SetNoDataValue(kHeatNoData);
  b1->SetDescription("heat");
  if (b1->RasterIO(GF_Write, 0, 0, g.cols, g.rows, const_cast<float*>(h.heat.data()), g.cols,
                   g.rows, GDT_Float32, 0, 0, nullptr) != CE_None)
    fail(ExitCode::Output, path, "cannot write heat band: " + last_gdal_error());
  if (with_classes) {
    GDALRasterBand* b2 = mem->GetRasterBand(2);
    // One no-data value per GeoTIFF: cells without a class are -1 in band 2 too.
    b2->SetNoDataValue(kHeatNoData);
    b2->SetDescription("class");
    std::vector<float> cls(h.class_index.size());
    for (size_t i = 0; i < cls.size(); ++i)
      cls[i] = h.class_index[i] == kClassNoData ? kHeatNoData : float(h.class_index[i]);
    if (b2->RasterIO(GF_Write, 0, 0, g.cols, g.rows, cls.data(), g.cols, g.rows, GDT_Float32, 0,
                     0, nullptr) != CE_None)
      fail(ExitCode::Output, path, "cannot write class band: " + last_gdal_error());
    CPLStringList names;
    for (const auto& n : h.class_names) names.AddString(n.c_str());
    b2->SetCategoryNames(names.List());
    // Category names live in the .aux.xml side file (what QGIS and gdalinfo show); the
    // same names also go into the TIFF's own metadata so they survive a pipe.
    for (size_t i = 0; i < h.class_names.size(); ++i)
      b2->SetMetadataItem(("CLASS_" + std::to_string(i)).c_str(), h.class_names[i].c_str());
    b2->SetMetadataItem("CLASS_COUNT", std::to_string(h.class_names.size()).c_str());
  }
  auto extra_band = [&](int index, const std::vector<float>& v, const char* name) {
    GDALRasterBand* b = mem->GetRasterBand(index);
    b->SetNoDataValue(kHeatNoData);
    b->SetDescription(name);
    if (b->RasterIO(GF_Write, 0, 0, g.cols, g.rows, const_cast<float*>(v.data()), g.cols, g.rows,
                    GDT_Float32, 0, 0, nullptr) != CE_None)
      fail(ExitCode::Output, path, std::string("cannot write ") + name + " band: " + last_gdal_error());
  };
  if (with_confidence) extra_band(kConfidenceBand, h.confidence, "confidence");
  if (with_novelty) extra_band(kNoveltyBand, h.novelty, "novelty");
  if (out.is_stdout()) co.SetNameValue("STREAMABLE_OUTPUT", "YES");
  clear_gdal_error();
  // Category names go to heat.tif.aux.xml (GDAL's PAM side file) for file outputs.
  const bool side_file = with_classes && !out.is_stdout();
  GdalStaging staged(out.temp_path(), "GTiff");
  DatasetPtr tif(drv->CreateCopy(staged.path().c_str(), mem.get(), FALSE, co.List(), nullptr, nullptr));
  if (!tif) fail(ExitCode::Output, path, "cannot write GeoTIFF: " + last_gdal_error());
  if (side_file) {
    CPLStringList names;
    for (const auto& n : h.class_names) names.AddString(n.c_str());
    tif->GetRasterBand(2)->SetCategoryNames(names.List());
  }
  tif.reset();
  const std::vector<std::string> sides = staged.finish(path);
  const bool have_aux = std::find(sides.begin(), sides.end(), ".aux.xml") != sides.end();
  // heat.tif and its side file of class names are committed together (to the open OutputBatch).
  if (side_file && have_aux) {
    AtomicOutput aux = out.companion(".aux.xml");
    out.commit();
    aux.commit();
  } else {
    std::remove((out.temp_path() + ".aux.xml").c_str());
    out.commit();
  }
}

void write_band_stack_to(const CellGrid& g, const std::vector<std::vector<float>>& bands,
                         const std::vector<std::string>& names, const std::string& temp_path,
                         const std::string& path, const HeatWriteOptions& options) {
  const DefaultStage stage("classify");
  init_gdal();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDriver* mem_drv = GetGDALDriverManager()->GetDriverByName("MEM");
  if (!drv || !mem_drv) fail(ExitCode::Internal, path, "GDAL has no GTiff driver");
  if (bands.empty()) fail(ExitCode::Internal, path, "no bands to write");
  DatasetPtr mem(mem_drv->Create("", g.cols, g.rows, int(bands.size()), GDT_Float32, nullptr));
  auto gt = g.geotransform();
  mem->SetGeoTransform(gt.data());
  const OGRSpatialReference srs = grid_srs(g, path);
  mem->SetSpatialRef(&srs);
  mem->SetMetadataItem("TIFFTAG_SOFTWARE", ("heatcover " + version_string()).c_str());
  for (size_t i = 0; i < bands.size(); ++i) {
    if (bands[i].size() != size_t(g.rows) * g.cols)
      fail(ExitCode::Internal, path, "band size does not match the grid");
    GDALRasterBand* b = mem->GetRasterBand(int(i) + 1);
    b->SetNoDataValue(kHeatNoData);
    if (i < names.size()) b->SetDescription(names[i].c_str());
    if (b->RasterIO(GF_Write, 0, 0, g.cols, g.rows, const_cast<float*>(bands[i].data()), g.cols, g.rows,
                    GDT_Float32, 0, 0, nullptr) != CE_None)
      fail(ExitCode::Output, path, "cannot write band " + std::to_string(i + 1) + ": " + last_gdal_error());
  }
  CPLStringList co;
  for (const auto& kv : options.creation_options) co.AddString(kv.c_str());
  if (!co.FetchNameValue("COMPRESS")) co.SetNameValue("COMPRESS", "DEFLATE");
  clear_gdal_error();
  GdalStaging staged(temp_path, "GTiff");
  DatasetPtr tif(drv->CreateCopy(staged.path().c_str(), mem.get(), FALSE, co.List(), nullptr, nullptr));
  if (!tif) fail(ExitCode::Output, path, "cannot write GeoTIFF: " + last_gdal_error());
  tif.reset();
  staged.finish(path);
  std::remove((temp_path + ".aux.xml").c_str());
}

}  // namespace heatcover::geo
