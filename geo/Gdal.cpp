#include "geo/Gdal.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_utils.h>

#include <cstdio>
#include <cstring>

#include <algorithm>
#include <filesystem>
#include <vector>
#include <mutex>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::geo {
namespace {
thread_local std::string t_last_error;
thread_local bool t_disk_full = false;  // an error since clear_gdal_error() said the disk is full

bool says_disk_full(const char* msg) {
  return std::strstr(msg, "disk is full") || std::strstr(msg, "No space left") || std::strstr(msg, "SQLITE_FULL");
}

void CPL_STDCALL collect_error(CPLErr level, CPLErrorNum, const char* msg) {
  if (level >= CE_Failure && msg) {
    t_last_error = msg;
    if (says_disk_full(msg)) t_disk_full = true;
  }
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
  // A full disk makes SQLite fail statement after statement; the first cause is what counts.
  if (t_disk_full) return "the disk is full (no space left on device)";
  std::string s = t_last_error;
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
void clear_gdal_error() {
  t_last_error.clear();
  t_disk_full = false;
  CPLErrorReset();
}

namespace {
// A truncated file opens (its header is at the start) and fails only when the missing pixels
// are read, possibly after outputs were started. Reading the last block of band 1 at open
// time reports it at once, for every command. Skipped for stdin (not seekable) and for
// drivers whose blocks are huge (decoding them would cost as much as the whole image).
void probe_last_block(GDALDataset& ds, const std::string& path) {
  if (path == "-" || ds.GetRasterCount() < 1 || ds.GetRasterXSize() < 1 || ds.GetRasterYSize() < 1) return;
  GDALRasterBand* band = ds.GetRasterBand(1);
  int bx = 0, by = 0;
  band->GetBlockSize(&bx, &by);
  const size_t bytes = size_t(std::max(bx, 1)) * size_t(std::max(by, 1)) *
                       size_t(GDALGetDataTypeSizeBytes(band->GetRasterDataType()));
  if (bx < 1 || by < 1 || bytes > (size_t(64) << 20)) return;
  const int nbx = (ds.GetRasterXSize() + bx - 1) / bx, nby = (ds.GetRasterYSize() + by - 1) / by;
  std::vector<unsigned char> buf(bytes);
  clear_gdal_error();
  if (band->ReadBlock(nbx - 1, nby - 1, buf.data()) != CE_None) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Input, path,
         "cannot read its pixels (truncated or damaged file?)" + (why.empty() ? std::string() : ": " + why));
  }
}
}  // namespace

bool is_network_path(const std::string& path) {
  for (const char* prefix : {"http://", "https://", "/vsicurl/", "/vsicurl_streaming/", "/vsis3/", "/vsis3_streaming/",
                             "/vsigs/", "/vsigs_streaming/", "/vsiaz/", "/vsiaz_streaming/", "/vsiadls/", "/vsioss/",
                             "/vsioss_streaming/", "/vsiswift/", "/vsiswift_streaming/", "/vsiwebhdfs/", "/vsihdfs/"})
    if (path.rfind(prefix, 0) == 0) return true;
  return false;
}

std::string gdal_path_for(const std::string& path) {
  if (path == "-") return "/vsistdin/";
  if (path.rfind("http://", 0) == 0 || path.rfind("https://", 0) == 0) return "/vsicurl/" + path;
  return path;
}

namespace {
DatasetPtr open_raster_with(const std::string& path, const std::vector<std::string>& open_options) {
  init_gdal();
  namespace fs = std::filesystem;
  const std::string gdal_path = gdal_path_for(path);
  if (path != "-" && path.rfind("/vsi", 0) != 0 && !is_network_path(path)) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(ExitCode::Input, path, "no such file");
    if (fs::is_directory(path, ec)) fail(ExitCode::Input, path, "is a directory, not a raster file");
  }
  std::vector<const char*> oo;
  for (const auto& o : open_options) oo.push_back(o.c_str());
  oo.push_back(nullptr);
  clear_gdal_error();
  DatasetPtr ds(GDALDataset::Open(gdal_path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr,
                                  open_options.empty() ? nullptr : oo.data()));
  if (!ds) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Input, path,
         (is_network_path(path) ? "cannot open it over the network or it is not a raster GDAL can read"
                                : "not a raster GDAL can read") +
             (why.empty() ? std::string() : " (" + why + ")"));
  }
  // A remote file is not probed: the last block would cost a request per open, and a read
  // error names the URL anyway.
  if (!is_network_path(path)) probe_last_block(*ds, path);
  return ds;
}
}  // namespace

DatasetPtr open_raster(const std::string& path) {
  return open_raster_with(path, {});
}

OpenedImage open_image(const std::string& path, const std::optional<double>& src_nodata,
                       const std::vector<std::string>& open_options) {
  OpenedImage out;
  out.base = open_raster_with(path, open_options);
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
    fail(ExitCode::Data, path, std::string("cannot apply --src-nodata ") + buf + " (" + last_gdal_error() + ")");
  out.vrt.reset(GDALDataset::FromHandle(vrt));
  return out;
}

DatasetPtr open_vector(const std::string& path) {
  init_gdal();
  namespace fs = std::filesystem;
  const std::string gdal_path = gdal_path_for(path);
  if (path != "-" && path.rfind("/vsi", 0) != 0 && !is_network_path(path)) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(ExitCode::Input, path, "no such file");
  }
  clear_gdal_error();
  DatasetPtr ds(GDALDataset::Open(gdal_path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!ds) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Input, path,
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

OGRSpatialReference srs_from_user(const std::string& text) {
  init_gdal();
  OGRSpatialReference s;
  clear_gdal_error();
  if (s.SetFromUserInput(text.c_str()) != OGRERR_NONE)
    fail(ExitCode::Crs, "", "cannot understand the CRS '" + text + "'");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

TransformPtr make_transform(const OGRSpatialReference& from, const OGRSpatialReference& to) {
  clear_gdal_error();
  TransformPtr t(OGRCreateCoordinateTransformation(&from, &to));
  if (!t) {
    const std::string why = last_gdal_error();
    fail(ExitCode::Crs, "", "no coordinate transformation between the CRSs" +
                                       (why.empty() ? std::string() : " (" + why + ")"));
  }
  return t;
}


void create_field(OGRLayer* layer, const std::string& name, OGRFieldType type, const std::string& path,
                  OGRFieldSubType subtype) {
  OGRFieldDefn def(name.c_str(), type);
  def.SetSubType(subtype);
  clear_gdal_error();
  if (layer->CreateField(&def) != OGRERR_NONE) {
    const std::string err = last_gdal_error();
    fail(ExitCode::Output, path, "cannot create field " + name + (err.empty() ? "" : " (" + err + ")"));
  }
}

}  // namespace heatcover::geo
