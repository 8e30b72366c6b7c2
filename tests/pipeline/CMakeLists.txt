# Tests of pipeline/ (one <Source>Test.cpp per source file).

heatcover_add_gtest(pipeline_export_command_tests
  SOURCES ExportCommandTest.cpp
  LIBS heatcover_export_fixtures
  LABELS cli)
heatcover_add_gtest(pipeline_render_command_tests
  SOURCES RenderCommandTest.cpp
  LIBS heatcover_export_fixtures
  LABELS cli)
heatcover_add_gtest(pipeline_missions_command_tests
  SOURCES MissionsCommandTest.cpp
  LIBS heatcover_export_fixtures
  LABELS cli)
