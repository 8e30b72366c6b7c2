# Tests of pipeline/ (one <Source>Test.cpp per source file).

# info and tile through the real binary (cli) on the real scenes (integration).
heatcover_add_gtest(pipeline_info_tile_tests
  SOURCES InfoCommandTest.cpp TileCommandTest.cpp
  LIBS heatcover_geo heatcover_testsupport PROJ::proj
  LABELS cli integration)
