# Tests of pipeline/ (the CLI). Each command's tests are their own binary.
heatcover_add_gtest(pipeline_cli_tests
  SOURCES CliTest.cpp
  LIBS heatcover_pipeline heatcover_testsupport
  LABELS unit cli)
