# Tests of export/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(export_routes_tests
  SOURCES RoutesGeoJsonTest.cpp
  LIBS heatcover_export heatcover_testsupport
  LABELS unit)
