# Tests of pipeline/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(pipeline_plan_tests
  SOURCES PlanCommandTest.cpp
  LIBS heatcover_export heatcover_geo heatcover_plan heatcover_testsupport
  LABELS cli)
heatcover_add_gtest(pipeline_bench_tests
  SOURCES BenchPaperTest.cpp
  LIBS heatcover_geo heatcover_testsupport
  LABELS cli)
