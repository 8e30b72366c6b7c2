# Tests of geo/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(geo_tests
  SOURCES GridCrsTest.cpp RasterTest.cpp CellPixelsTest.cpp TilerTest.cpp RasterInfoJsonTest.cpp CellLayerTest.cpp
          HeatRasterTest.cpp GridPlacementTest.cpp
  LIBS heatcover_geo
  LABELS unit)
heatcover_add_gtest(geo_mission_vectors_tests
  SOURCES MissionVectorsTest.cpp
  LIBS heatcover_geo heatcover_plan heatcover_testsupport
  LABELS unit)
