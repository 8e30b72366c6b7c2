# Tests of pipeline/ (one <Source>Test.cpp per source file).

heatcover_add_gtest(classify_command_tests
  SOURCES ClassifyCommandTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL
  LABELS cli)
