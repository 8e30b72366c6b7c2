# Tests of export/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(export_routes_tests
  SOURCES RoutesGeoJsonTest.cpp
  LIBS heatcover_export heatcover_testsupport
  LABELS unit)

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

heatcover_add_gtest(export_format_registry_tests
  SOURCES FormatRegistryTest.cpp ToyFormat.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_dji_wpml_tests
  SOURCES DjiWpmlTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_litchi_tests
  SOURCES LitchiTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)

heatcover_add_gtest(export_waypoint_ceiling_tests
  SOURCES WaypointCeilingTest.cpp
  LIBS heatcover_export_fixtures
  LABELS unit)
