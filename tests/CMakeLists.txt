# One test binary per module, registered with CTest labels (unit, cli, integration,
# robustness) so `ctest -L unit` stays quick.
set(HEATCOVER_BIN $<TARGET_FILE:heatcover>)
set(HEATCOVER_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(HEATCOVER_SAMPLES ${CMAKE_SOURCE_DIR}/samples)
# The output checker, copied from shared/tools (tests/tools/PROVENANCE.md).
set(HEATCOVER_CHECK_OUTPUTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/check-outputs/check)

# heatcover_add_gtest(NAME SOURCES ... LIBS ... LABELS ...)
function(heatcover_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${name} PRIVATE ${HEATCOVER_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    HEATCOVER_BIN="$<TARGET_FILE:heatcover>"
    HEATCOVER_TEST_DATA="${HEATCOVER_TEST_DATA}"
    HEATCOVER_SAMPLES="${HEATCOVER_SAMPLES}"
    HEATCOVER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HEATCOVER_CHECK_OUTPUTS="${HEATCOVER_CHECK_OUTPUTS}")
  add_dependencies(${name} heatcover)
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_library(heatcover_testsupport STATIC support/TestSupport.cpp)
target_include_directories(heatcover_testsupport PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heatcover_testsupport PUBLIC heatcover_core GTest::gtest)
target_compile_definitions(heatcover_testsupport PRIVATE HEATCOVER_BIN="$<TARGET_FILE:heatcover>")

add_subdirectory(core)
add_subdirectory(geo)
add_subdirectory(classify)
add_subdirectory(plan)
add_subdirectory(export)
add_subdirectory(pipeline)
add_subdirectory(robustness)
add_subdirectory(qgis)
