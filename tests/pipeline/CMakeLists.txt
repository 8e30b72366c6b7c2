# Tests of pipeline/ (the CLI). Each command's tests are their own binary.
heatcover_add_gtest(pipeline_cli_tests
  SOURCES CliTest.cpp
  LIBS heatcover_pipeline heatcover_testsupport
  LABELS unit cli)

heatcover_add_gtest(pipeline_plan_tests
  SOURCES PlanCommandTest.cpp
  LIBS heatcover_export heatcover_geo heatcover_plan heatcover_testsupport
  LABELS cli)
