# Tests of pipeline/ (the CLI). Each command's tests are their own binary.
heatcover_add_gtest(pipeline_cli_tests
  SOURCES CliTest.cpp
  LIBS heatcover_pipeline heatcover_testsupport
  LABELS unit cli)

heatcover_add_gtest(pipeline_registry_tests
  SOURCES RegistryTest.cpp
  LIBS heatcover_pipeline heatcover_export_fixtures
  LABELS unit cli)

heatcover_add_gtest(pipeline_plan_tests
  SOURCES PlanCommandTest.cpp
  LIBS heatcover_export heatcover_geo heatcover_plan heatcover_testsupport
  LABELS cli)
heatcover_add_gtest(pipeline_plan_mission_tests
  SOURCES PlanMissionTest.cpp VehicleProfileTest.cpp RunMissionTest.cpp WindAndLaunchTest.cpp
  LIBS heatcover_pipeline heatcover_testsupport
  LABELS unit)
heatcover_add_gtest(pipeline_detection_tests
  SOURCES DetectionTest.cpp
  LIBS heatcover_pipeline heatcover_testsupport
  LABELS unit cli)
heatcover_add_gtest(pipeline_bench_tests
  SOURCES BenchPaperTest.cpp
  LIBS heatcover_geo heatcover_testsupport
  LABELS cli)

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

# info and tile through the real binary (cli) on the real scenes (integration).
heatcover_add_gtest(pipeline_info_tile_tests
  SOURCES InfoCommandTest.cpp TileCommandTest.cpp
  LIBS heatcover_geo heatcover_testsupport PROJ::proj
  LABELS cli integration long)
heatcover_add_gtest(classify_command_tests
  SOURCES ClassifyCommandTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL
  LABELS cli long
  FIXTURES haiti)

heatcover_add_gtest(pipeline_bench_top_tests
  SOURCES BenchTopTest.cpp
  LIBS heatcover_testsupport
  LABELS cli)
heatcover_add_gtest(pipeline_plan_constraints_tests
  SOURCES PlanConstraintsTest.cpp
  LIBS heatcover_geo heatcover_plan heatcover_testsupport
  LABELS cli)
heatcover_add_gtest(pipeline_export_haiti_tests
  SOURCES ExportHaitiTest.cpp
  LIBS heatcover_export_fixtures
  LABELS integration long
  FIXTURES haiti)

heatcover_add_gtest(pipeline_run_tests
  SOURCES RunCommandTest.cpp
  LIBS heatcover_testsupport
  LABELS cli integration long
  FIXTURES haiti)

# Ground-station files measured with their own geodesic against endurance - reserve.
heatcover_add_gtest(pipeline_fly_tests
  SOURCES FlyAsExportedTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL PROJ::proj
  LABELS cli integration long
  FIXTURES haiti haiti-run)

# The README and docs/, help texts and BENCHMARKS.md agree with the tool (cheap: --model, small inputs).
heatcover_add_gtest(pipeline_consistency_tests
  SOURCES ConsistencyTest.cpp
  LIBS heatcover_export_fixtures GDAL::GDAL
  LABELS cli
  FIXTURES haiti)

# Cloud-Optimized GeoTIFFs over HTTP (tests/geo/range_server.py on 127.0.0.1) and sharded
# runs on one grid (samples/shards, GNU parallel, gdalbuildvrt): docs/large-imagery.md.
heatcover_add_gtest(pipeline_cog_http_tests
  SOURCES CogHttpTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL
  LABELS cli integration long
  FIXTURES haiti)
heatcover_add_gtest(pipeline_shard_tests
  SOURCES ShardTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL
  LABELS cli integration long
  FIXTURES haiti)
# --sorties through the real binary: the synthetic raster and the Haiti sample.
heatcover_add_gtest(pipeline_sorties_tests
  SOURCES SortiesTest.cpp
  LIBS heatcover_export_fixtures GDAL::GDAL
  LABELS cli
  FIXTURES haiti)
heatcover_add_gtest(pipeline_covered_tests
  SOURCES CoveredTest.cpp
  LIBS heatcover_pipeline heatcover_robustness_support heatcover_testsupport
  LABELS cli)
# --threads: byte-identical outputs for 1, 2, 3 threads; GDAL_NUM_THREADS; Ctrl-C with workers.
heatcover_add_gtest(threads_tests
  SOURCES ThreadsTest.cpp
  LIBS heatcover_classify heatcover_robustness_support
  LABELS cli
  FIXTURES haiti)
# The Swellendam sample: classify through --class-map and --profile on its split=train labels
# (hand polygons, OSM lines and footprints), scored on the split=test regions.
# Both classify runs are made once by the fixture `swellendam` (support/SwellendamFixture.hpp).
heatcover_add_gtest(pipeline_swellendam_tests
  SOURCES SwellendamTest.cpp
  LIBS heatcover_testsupport
  LABELS cli integration long
  FIXTURES swellendam)
heatcover_add_gtest(pipeline_wind_launch_tests
  SOURCES WindLaunchCommandTest.cpp
  LIBS heatcover_testsupport GDAL::GDAL
  LABELS cli
  FIXTURES haiti)
