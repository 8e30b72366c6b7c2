#pragma once
// "-" as an input raster: stdin is copied to a temporary file first, because the image
// is opened more than once (description, then pixel reading) and GDAL's drivers need
// random access. The file is removed when the object goes out of scope.
#include <string>

namespace heatcover::geo {

class StdinRaster {
 public:
  // path "-" spools stdin; any other path is used as is.
  explicit StdinRaster(const std::string& path);
  ~StdinRaster();
  StdinRaster(const StdinRaster&) = delete;
  StdinRaster& operator=(const StdinRaster&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool owned_ = false;
};

}  // namespace heatcover::geo
