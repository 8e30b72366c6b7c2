# heatcover_export (namespace heatcover::out): routes GeoJSON, KML, GPX, .plan, .waypoints,
# GeoPackage, the SQLite mission record, the quick-look PNG.
add_library(heatcover_export STATIC
  RoutesGeoJson.cpp
)
target_link_libraries(heatcover_export PUBLIC heatcover_geo heatcover_plan SQLite::SQLite3 ${OpenCV_LIBS})
target_include_directories(heatcover_export SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(heatcover_export PRIVATE ${HEATCOVER_WARNINGS})
