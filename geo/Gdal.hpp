#pragma once
// RAII for GDAL/OGR handles and the one place where GDAL is initialised and its error
// messages are captured (so they become one-line heatcover::Error messages instead of
// being printed by GDAL).
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace heatcover::geo {

struct GdalDatasetCloser {
  void operator()(GDALDataset* ds) const noexcept {
    if (ds) GDALClose(GDALDataset::ToHandle(ds));
  }
};
using DatasetPtr = std::unique_ptr<GDALDataset, GdalDatasetCloser>;

struct OgrFeatureDeleter {
  void operator()(OGRFeature* f) const noexcept { OGRFeature::DestroyFeature(f); }
};
using FeaturePtr = std::unique_ptr<OGRFeature, OgrFeatureDeleter>;

struct OgrTransformDeleter {
  void operator()(OGRCoordinateTransformation* t) const noexcept {
    OGRCoordinateTransformation::DestroyCT(t);
  }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, OgrTransformDeleter>;

// Registers drivers, installs the error collector, sets the options heatcover relies on
// (no .aux.xml side files, traditional lon/lat axis order handled per SRS). Idempotent.
void init_gdal();

// The last error GDAL reported on this thread since clear_gdal_error(), one line.
std::string last_gdal_error();
void clear_gdal_error();

// Opens a raster for reading; throws Error(Input/Data) naming path (and the stage open on
// this thread, core/ErrorContext.hpp, as every error here).
// "-" reads from stdin (/vsistdin/).
DatasetPtr open_raster(const std::string& path);
// Added (additive): opens an image like open_raster; when src_nodata is set, returns a
// VRT over it that declares that no-data value on every band (base keeps the image open).
struct OpenedImage {
  DatasetPtr base;
  DatasetPtr vrt;  // set when a no-data override applies
  GDALDataset* get() const { return vrt ? vrt.get() : base.get(); }
};
// open_options (added, additive): GDAL open options, e.g. OVERVIEW_LEVEL=2 only (geo/Overview.hpp).
OpenedImage open_image(const std::string& path, const std::optional<double>& src_nodata,
                       const std::vector<std::string>& open_options = {});
// Added: a path GDAL reads over the network (/vsicurl/, /vsis3/, /vsigs/, /vsiaz/, ...,
// and http:// or https:// URLs, which are read through /vsicurl/).
bool is_network_path(const std::string& path);
// The name GDAL opens for path: "/vsistdin/" for "-", "/vsicurl/URL" for an http(s) URL.
std::string gdal_path_for(const std::string& path);
// Opens a vector dataset for reading; throws Error(Input) naming path.
DatasetPtr open_vector(const std::string& path);

// WGS84 with lon/lat axis order (OAMS_TRADITIONAL_GIS_ORDER).
OGRSpatialReference wgs84();
// An SRS from WKT/EPSG/PROJ text with traditional axis order; throws Error(Crs).
OGRSpatialReference srs_from_user(const std::string& text);
// Transformation; throws Error(Crs).
TransformPtr make_transform(const OGRSpatialReference& from, const OGRSpatialReference& to);

// Adds a field to a layer being written to path; throws Error(Output) "cannot create field
// NAME (GDAL's message)" naming path.
void create_field(OGRLayer* layer, const std::string& name, OGRFieldType type, const std::string& path,
                  OGRFieldSubType subtype = OFSTNone);

}  // namespace heatcover::geo
