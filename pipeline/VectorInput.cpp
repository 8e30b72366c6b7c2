#include "pipeline/VectorInput.hpp"

#include <filesystem>

#include "core/Error.hpp"
#include "core/Text.hpp"

namespace heatcover::pipeline {

geo::DatasetPtr open_vector_input(const std::string& path) {
  namespace fs = std::filesystem;
  geo::init_gdal();
  if (lower(fs::path(path).extension().string()) != ".csv") return geo::open_vector(path);
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(ExitCode::Input, path, "no such file");
  if (fs::is_directory(path, ec)) fail(ExitCode::Input, path, "is a directory");
  const char* open_options[] = {"X_POSSIBLE_NAMES=lon,longitude,lng,long,x", "Y_POSSIBLE_NAMES=lat,latitude,y",
                                "KEEP_GEOM_COLUMNS=NO", "AUTODETECT_TYPE=NO", nullptr};
  const char* drivers[] = {"CSV", nullptr};
  geo::clear_gdal_error();
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, open_options));
  if (!ds) {
    const std::string why = geo::last_gdal_error();
    fail(ExitCode::Input, path, "not a CSV file GDAL can read" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  return ds;
}

}  // namespace heatcover::pipeline
