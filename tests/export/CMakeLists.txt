# Tests of export/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(export_routes_tests
  SOURCES RoutesGeoJsonTest.cpp
  LIBS heatcover_export heatcover_testsupport
  LABELS unit)

add_library(heatcover_export_fixtures STATIC ExportFixtures.cpp)
target_include_directories(heatcover_export_fixtures PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(heatcover_export_fixtures PUBLIC heatcover_export heatcover_testsupport)
target_compile_definitions(heatcover_export_fixtures PRIVATE
  HEATCOVER_TEST_DATA="${HEATCOVER_TEST_DATA}" HEATCOVER_CHECK_OUTPUTS="${HEATCOVER_CHECK_OUTPUTS}")

heatcover_add_gtest(export_options_check_tests
  SOURCES ExportOptionsCheckTest.cpp
  LIBS heatcover_export heatcover_testsupport
  LABELS unit)

heatcover_add_gtest(export_ground_station_tests
  SOURCES GroundStationTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_ogr_writers_tests
  SOURCES OgrWritersTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_mission_record_tests
  SOURCES MissionRecordTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_dem_tests
  SOURCES DemTest.cpp
  LIBS heatcover_export heatcover_testsupport
  LABELS unit)

heatcover_add_gtest(export_render_tests
  SOURCES RenderTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_qgis_styles_tests
  SOURCES QgisStylesTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)
