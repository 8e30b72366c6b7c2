# Tests of geo/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(geo_heatraster_tests
  SOURCES HeatRasterTest.cpp
  LIBS heatcover_geo heatcover_testsupport
  LABELS unit)
