# One test binary per module, registered with CTest labels (unit, cli, integration,
# robustness) so `ctest -L unit` stays quick.
set(HEATCOVER_BIN $<TARGET_FILE:heatcover>)
set(HEATCOVER_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(HEATCOVER_SAMPLES ${CMAKE_SOURCE_DIR}/samples)
# The output checker, copied from shared/tools (tests/tools/PROVENANCE.md).
set(HEATCOVER_CHECK_OUTPUTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/check-outputs/check)
# Files made once per build and shared by test programs (support/HaitiFixture.hpp).
set(HEATCOVER_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
# No test passes or fails on wall-clock time. A hang is caught by this kill timeout, far
# beyond what any test needs on a loaded 2-core machine (tests/robustness bound each
# command at 300 s too); ctest reports such a test as "Timeout".
set(HEATCOVER_TEST_TIMEOUT_S 900)

# heatcover_add_gtest(NAME SOURCES ... LIBS ... LABELS ... [FIXTURES haiti])
# LABELS: unit (no binary run), cli, integration, robustness, and `long` for the programs
# whose tests train on or run the whole pipeline over real scenes; every other program is
# labelled `quick`, so `ctest -L quick` is the inner loop (the README's command runs all).
# FIXTURES: CTest fixtures the tests need (haiti: the trained sample, support/HaitiFixture.hpp;
# haiti-run: a run folder made with it;
# swellendam: its two classify runs, support/SwellendamFixture.hpp).
function(heatcover_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;FIXTURES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # Every program links the shared fixtures (support/: runs of the binary, rasters, grids,
  # the trained Haiti sample).
  target_link_libraries(${name} PRIVATE ${T_LIBS} heatcover_testsupport GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${name} PRIVATE ${HEATCOVER_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    HEATCOVER_BIN="$<TARGET_FILE:heatcover>"
    HEATCOVER_TEST_DATA="${HEATCOVER_TEST_DATA}"
    HEATCOVER_SAMPLES="${HEATCOVER_SAMPLES}"
    HEATCOVER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HEATCOVER_CHECK_OUTPUTS="${HEATCOVER_CHECK_OUTPUTS}")
  add_dependencies(${name} heatcover)
  set(labels ${T_LABELS})
  if(NOT "long" IN_LIST labels)
    list(APPEND labels quick)
  endif()
  # List-valued properties (several labels) do not survive gtest_discover_tests' PROPERTIES;
  # a script run by ctest after the discovered tests are defined sets them on each test.
  gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  set(props "LABELS \"${labels}\" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}")
  # The programs of long tests start before the quick ones (ctest orders by COST when it has
  # no timings of an earlier run, as on a fresh clone), so no long test is left for the end.
  if("long" IN_LIST labels)
    string(APPEND props " COST 100")
  endif()
  if(T_FIXTURES)
    string(APPEND props " FIXTURES_REQUIRED \"${T_FIXTURES}\"")
  endif()
  file(WRITE "${script}" "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES ${props})\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

add_library(heatcover_testsupport STATIC support/TestSupport.cpp support/HaitiFixture.cpp support/SwellendamFixture.cpp support/Rasters.cpp
  support/SyntheticRaster.cpp support/Grids.cpp support/Vectors.cpp)
target_include_directories(heatcover_testsupport PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heatcover_testsupport PUBLIC heatcover_geo heatcover_core GDAL::GDAL GTest::gtest)
target_compile_options(heatcover_testsupport PRIVATE ${HEATCOVER_WARNINGS})
target_compile_definitions(heatcover_testsupport PRIVATE HEATCOVER_BIN="$<TARGET_FILE:heatcover>"
  HEATCOVER_SAMPLES="${HEATCOVER_SAMPLES}" HEATCOVER_FIXTURE_DIR="${HEATCOVER_FIXTURE_DIR}")

# Routes, heat rasters and ground-station samples for the tests of export/ and of the
# commands that export (support/Exports.hpp); links export/, so apart from heatcover_testsupport.
add_library(heatcover_export_fixtures STATIC support/Exports.cpp)
target_include_directories(heatcover_export_fixtures PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heatcover_export_fixtures PUBLIC heatcover_export heatcover_testsupport)
target_compile_options(heatcover_export_fixtures PRIVATE ${HEATCOVER_WARNINGS})
target_compile_definitions(heatcover_export_fixtures PRIVATE
  HEATCOVER_TEST_DATA="${HEATCOVER_TEST_DATA}" HEATCOVER_CHECK_OUTPUTS="${HEATCOVER_CHECK_OUTPUTS}")

# The CTest fixtures: the samples trained or classified once before the tests that need them
# (COST 2000: started first, so the tests that wait for them are not held up).
add_executable(heatcover_make_fixtures support/MakeFixtures.cpp)
target_link_libraries(heatcover_make_fixtures PRIVATE heatcover_testsupport)
add_dependencies(heatcover_make_fixtures heatcover)
add_test(NAME fixture.haiti COMMAND heatcover_make_fixtures haiti)
set_tests_properties(fixture.haiti PROPERTIES FIXTURES_SETUP haiti TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
  LABELS "quick;fixture" COST 2000)
# The CTest fixture `haiti-run`: one run folder of the sample, made with the trained model.
add_test(NAME fixture.haiti-run COMMAND heatcover_make_fixtures haiti-run)
set_tests_properties(fixture.haiti-run PROPERTIES FIXTURES_SETUP haiti-run FIXTURES_REQUIRED haiti
  TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S} LABELS "long;fixture" COST 2000)
# The CTest fixture `swellendam`: both classify runs of the Swellendam tests, once.
add_test(NAME fixture.swellendam COMMAND heatcover_make_fixtures swellendam)
set_tests_properties(fixture.swellendam PROPERTIES FIXTURES_SETUP swellendam TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
  LABELS "long;fixture" COST 2000)

add_subdirectory(core)
add_subdirectory(geo)
add_subdirectory(classify)
add_subdirectory(plan)
add_subdirectory(export)
add_subdirectory(pipeline)
add_subdirectory(robustness)
add_subdirectory(qgis)
add_subdirectory(packaging)

# The shell examples of the README and of every page of docs/, run as written on the bundled
# sample in one scratch folder (tests/tools/doc_examples.py: ```sh blocks in order; `<!--
# example: ... -->` comments above a block say what is skipped and why, or name an input no
# earlier block writes). The pages run in this order, as a reader would go through them (a
# page uses the heat raster, routes and record of the pages before it); any other page of
# docs/ runs after them, by name.
set(HEATCOVER_DOC_PAGES info tile classify samples plan sorties missions-over-time export render run
    missions bench large-imagery mission-record qgis)
set(doc_args --doc ${CMAKE_SOURCE_DIR}/README.md)
foreach(page ${HEATCOVER_DOC_PAGES})
  list(APPEND doc_args --doc ${CMAKE_SOURCE_DIR}/docs/${page}.md)
endforeach()
add_test(NAME DocExamples.ReadmeAndDocs
  COMMAND ${HEATCOVER_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/doc_examples.py
          ${doc_args} --pages ${CMAKE_SOURCE_DIR}/docs --heatcover $<TARGET_FILE:heatcover>
          --repo ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/doc-examples)
set_tests_properties(DocExamples.ReadmeAndDocs PROPERTIES LABELS "cli;long" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S} COST 1000
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# ... and the runner itself runs, skips and reports a failing example as such.
add_test(NAME DocExamples.FailingExampleFails
  COMMAND ${HEATCOVER_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/doc_examples.py
          --doc ${CMAKE_CURRENT_SOURCE_DIR}/tools/data/failing-example.md --heatcover $<TARGET_FILE:heatcover>
          --repo ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/failing-example)
set_tests_properties(DocExamples.FailingExampleFails PROPERTIES LABELS "cli" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
  PASS_REGULAR_EXPRESSION "failing-example.md: 2 blocks run, 1 skipped, 1 failed")

# scripts/top-exact (BENCHMARKS.md "Team orienteering"): exact optima of two Chao instances
# whose listed best-known scores the search does not reach with Euclidean lengths, each also
# under the other distance convention (needs cbc, Debian coinor-cbc).
foreach(case "p5.3.e;;95" "p5.3.e;--truncated;110" "p6.4.k;;528" "p6.4.k;--truncated;564")
  list(GET case 0 instance)
  list(GET case 1 flag)
  list(GET case 2 optimum)
  set(name "TopExact.${instance}${flag}")
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/top-exact
           ${HEATCOVER_TEST_DATA}/top/${instance}.txt ${flag})
  set_tests_properties(${name} PROPERTIES LABELS "unit" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
    PASS_REGULAR_EXPRESSION "status: Optimal - objective value ${optimum}\\.0+; score of the routes: ${optimum}\n")
endforeach()
# ... and refuses a file that is not an instance, in one line naming it.
add_test(NAME TopExact.RefusesANonInstance COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/top-exact
         ${HEATCOVER_TEST_DATA}/top/README.md)
set_tests_properties(TopExact.RefusesANonInstance PROPERTIES LABELS "unit" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
  PASS_REGULAR_EXPRESSION "^top-exact: [^\n]*/top/README.md: not a Chao TOP instance [^\n]*\n$")
