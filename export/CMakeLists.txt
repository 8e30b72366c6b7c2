# heatcover_export (namespace heatcover::out): routes GeoJSON, KML, GPX, .plan, .waypoints, DJI .kmz, Litchi .csv,
# GeoPackage, the SQLite mission record, the quick-look PNG.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(JSONC REQUIRED IMPORTED_TARGET json-c)
add_library(heatcover_export STATIC
  RoutesGeoJson.cpp
  Export.cpp
  ExportOptionsCheck.cpp
  FormatRegistry.cpp
  Formats.cpp
  MissionItems.cpp
  Dem.cpp
  QgcPlan.cpp
  JsonText.cpp
  Wpl.cpp
  Dji.cpp
  DjiWpml.cpp
  Litchi.cpp
  WaypointCeiling.cpp
  OgrWriters.cpp
  Cells.cpp
  Render.cpp
  Sha256.cpp
  MissionRecord.cpp
  RecordLock.cpp
  RecordCoverage.cpp
  RecordDetection.cpp
  QgisStyles.cpp
)
target_link_libraries(heatcover_export PUBLIC heatcover_geo heatcover_plan SQLite::SQLite3 ${OpenCV_LIBS}
  PRIVATE OpenSSL::Crypto PkgConfig::JSONC)
target_include_directories(heatcover_export SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(heatcover_export PRIVATE ${HEATCOVER_WARNINGS})
