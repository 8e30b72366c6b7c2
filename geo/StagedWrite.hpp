#pragma once
// GDAL's text drivers (GeoJSON, KML, GPX, CSV, ...) drop the errors of the writes beneath
// them: on a full disk they leave a short file and report nothing, and SQLite's errors reach
// GDAL's messages only in part. An output written through GDAL is therefore made in /vsimem/
// and copied to its temporary file by finish(), which checks every byte, the fsync and the
// close (core/CheckedFile.hpp). A GeoPackage too large to hold in memory (a cell grid of
// millions of cells) is written in place: SQLite reports its own write errors then.
//
//   AtomicOutput out(path, overwrite);
//   GdalStaging staged(out.temp_path(), "GeoJSON");
//   { DatasetPtr ds(drv->Create(staged.path().c_str(), ...)); ... }   // closed here
//   staged.finish(path);
//   out.commit();
#include <string>
#include <vector>

namespace heatcover::geo {

class GdalStaging {
 public:
  // large: the output may not fit in memory (written in place when its driver allows).
  GdalStaging(std::string temp_path, const std::string& driver, bool large = false);
  ~GdalStaging();
  GdalStaging(const GdalStaging&) = delete;
  GdalStaging& operator=(const GdalStaging&) = delete;

  // The name GDAL writes to.
  const std::string& path() const { return staged_; }
  // After GDAL has closed the dataset: reports a GDAL error raised meanwhile, then copies the
  // file and the side files GDAL made beside it (NAME.aux.xml) next to the temporary file.
  // Returns the suffixes of those side files (".aux.xml"). Throws Error(Output) naming display.
  std::vector<std::string> finish(const std::string& display);

 private:
  std::string temp_;
  std::string dir_;     // the /vsimem/ folder ("" when GDAL writes temp_ itself)
  std::string staged_;
};

// True for the drivers that may write in place (GPKG, SQLite: their write errors are reported)
// or must (ESRI Shapefile: several files).
bool driver_writes_in_place(const std::string& driver, bool large);

}  // namespace heatcover::geo
