#include "geo/StagedWrite.hpp"

#include <cpl_vsi.h>

#include <atomic>
#include <filesystem>
#include <string_view>

#include <unistd.h>

#include "core/CheckedFile.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"

namespace fs = std::filesystem;

namespace heatcover::geo {
namespace {
std::atomic<unsigned> g_staging_counter{0};

// Copies a /vsimem/ file, or a folder of them (a driver that writes a folder dataset, such as
// FlatGeobuf for a name without .fgb), to the disk with checked writes.
void copy_out(const std::string& from, const std::string& to, const std::string& display) {
  VSIStatBufL st;
  if (VSIStatL(from.c_str(), &st) == 0 && VSI_ISDIR(st.st_mode)) {
    std::error_code ec;
    fs::create_directory(to, ec);
    if (ec) fail(ExitCode::Output, display, "cannot write: " + ec.message());
    char** names = VSIReadDir(from.c_str());
    for (char** n = names; n && *n; ++n)
      if (std::string(*n) != "." && std::string(*n) != "..") copy_out(from + "/" + *n, to + "/" + *n, display);
    CSLDestroy(names);
    return;
  }
  vsi_l_offset size = 0;
  GByte* data = VSIGetMemFileBuffer(from.c_str(), &size, FALSE);
  write_file_checked(to, std::string_view(reinterpret_cast<const char*>(data), data ? size_t(size) : 0), display);
}
}  // namespace

bool driver_writes_in_place(const std::string& driver, bool large) {
  return driver == "ESRI Shapefile" || (large && (driver == "GPKG" || driver == "SQLite"));
}

GdalStaging::GdalStaging(std::string temp_path, const std::string& driver, bool large)
    : temp_(std::move(temp_path)) {
  // A GDAL virtual file (/vsimem/) is already memory: its writer copies it out with checks.
  if (driver_writes_in_place(driver, large) || temp_.rfind("/vsi", 0) == 0) {
    staged_ = temp_;
    return;
  }
  dir_ = "/vsimem/heatcover-staged-" + std::to_string(::getpid()) + "-" + std::to_string(g_staging_counter++);
  staged_ = dir_ + "/" + fs::path(temp_).filename().string();
  VSIMkdir(dir_.c_str(), 0755);
}

GdalStaging::~GdalStaging() {
  if (!dir_.empty()) VSIRmdirRecursive(dir_.c_str());
}

std::vector<std::string> GdalStaging::finish(const std::string& display) {
  if (!last_gdal_error().empty()) fail(ExitCode::Output, display, "cannot write: " + last_gdal_error());
  std::vector<std::string> side_suffixes;
  if (dir_.empty()) return side_suffixes;
  const std::string base = fs::path(staged_).filename().string();
  char** names = VSIReadDir(dir_.c_str());
  std::vector<std::string> files;
  for (char** n = names; n && *n; ++n) files.emplace_back(*n);
  CSLDestroy(names);
  bool have_main = false;
  for (const auto& name : files) {
    if (name == "." || name == "..") continue;
    std::string suffix;
    if (name == base) {
      have_main = true;
    } else if (name.rfind(base, 0) == 0) {
      suffix = name.substr(base.size());
      side_suffixes.push_back(suffix);
    } else {
      continue;
    }
    copy_out(dir_ + "/" + name, temp_ + suffix, display);
  }
  if (!have_main) fail(ExitCode::Output, display, "cannot write: GDAL wrote nothing");
  return side_suffixes;
}

}  // namespace heatcover::geo
