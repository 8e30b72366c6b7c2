#include "geo/Gdal.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_utils.h>

#include <cstdio>

#include <filesystem>
#include <mutex>

#include "core/Error.hpp"

namespace heatcover::geo {
namespace {
thread_local std::string t_last_error;

void CPL_STDCALL collect_error(CPLErr level, CPLErrorNum, const char* msg) {
  if (level >= CE_Failure && msg) t_last_error = msg;
}
}  // namespace

void init_gdal() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetConfigOption("CPL_LOG", nullptr);
    CPLSetErrorHandler(collect_error);
  });
}

std::string last_gdal_error() {
  std::string s = t_last_error;
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
void clear_gdal_error() {
  t_last_error.clear();
  CPLErrorReset();
}

DatasetPtr open_raster(const std::string& path, const std::string& stage) {
  init_gdal();
  namespace fs = std::filesystem;
  const std::string gdal_path = path == "-" ? std::string("/vsistdin/") : path;
  if (path != "-" && path.rfind("/vsi", 0) != 0) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(ExitCode::Input, stage, path, "no such file");
    if (fs::is_directory(path, ec)) fail(ExitCode::Input, stage, path, "is a directory, not a raster file");
  }
  clear_gdal_error();
  DatasetPtr ds(GDALDataset::Open(gdal_path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Input, stage, path,
         "not a raster GDAL can read" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  return ds;
}

OpenedImage open_image(const std::string& path, const std::string& stage,
                       const std::optional<double>& src_nodata) {
  OpenedImage out;
  out.base = open_raster(path, stage);
  if (!src_nodata) return out;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", *src_nodata);
  const char* args[] = {"-of", "VRT", "-a_nodata", buf, nullptr};
  GDALTranslateOptions* opts = GDALTranslateOptionsNew(const_cast<char**>(args), nullptr);
  clear_gdal_error();
  int usage_error = 0;
  GDALDatasetH vrt = GDALTranslate("", GDALDataset::ToHandle(out.base.get()), opts, &usage_error);
  GDALTranslateOptionsFree(opts);
  if (!vrt)
    fail(ExitCode::Data, stage, path, std::string("cannot apply --src-nodata ") + buf + " (" + last_gdal_error() + ")");
  out.vrt.reset(GDALDataset::FromHandle(vrt));
  return out;
}

DatasetPtr open_vector(const std::string& path, const std::string& stage) {
  init_gdal();
  namespace fs = std::filesystem;
  const std::string gdal_path = path == "-" ? std::string("/vsistdin/") : path;
  if (path != "-" && path.rfind("/vsi", 0) != 0) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(ExitCode::Input, stage, path, "no such file");
  }
  clear_gdal_error();
  DatasetPtr ds(GDALDataset::Open(gdal_path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!ds) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Input, stage, path,
         "not a vector file GDAL can read" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  return ds;
}

OGRSpatialReference wgs84() {
  OGRSpatialReference s;
  s.SetWellKnownGeogCS("WGS84");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

OGRSpatialReference srs_from_user(const std::string& text, const std::string& stage) {
  init_gdal();
  OGRSpatialReference s;
  clear_gdal_error();
  if (s.SetFromUserInput(text.c_str()) != OGRERR_NONE)
    fail(ExitCode::Crs, stage, "", "cannot understand the CRS '" + text + "'");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

TransformPtr make_transform(const OGRSpatialReference& from, const OGRSpatialReference& to,
                            const std::string& stage) {
  clear_gdal_error();
  TransformPtr t(OGRCreateCoordinateTransformation(&from, &to));
  if (!t) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Crs, stage, "", "no coordinate transformation between the CRSs" +
                                       (why.empty() ? std::string() : " (" + why + ")"));
  }
  return t;
}

}  // namespace heatcover::geo
