# Tests of geo/ (one <Source>Test.cpp per source file).
add_library(heatcover_geotestsupport STATIC SyntheticRaster.cpp)
target_include_directories(heatcover_geotestsupport PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(heatcover_geotestsupport PUBLIC heatcover_geo)

heatcover_add_gtest(geo_tests
  SOURCES GridCrsTest.cpp RasterTest.cpp CellPixelsTest.cpp TilerTest.cpp RasterInfoJsonTest.cpp CellLayerTest.cpp
          HeatRasterTest.cpp GridPlacementTest.cpp
  LIBS heatcover_geo heatcover_geotestsupport heatcover_testsupport
  LABELS unit)
heatcover_add_gtest(geo_mission_vectors_tests
  SOURCES MissionVectorsTest.cpp
  LIBS heatcover_geo heatcover_plan heatcover_testsupport
  LABELS unit)
