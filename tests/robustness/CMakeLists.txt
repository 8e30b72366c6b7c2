# Robustness suite: bad inputs through the real binary, signals, kills, determinism.
add_library(heatcover_robustness_support STATIC RobustnessSupport.cpp)
target_include_directories(heatcover_robustness_support PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(heatcover_robustness_support PUBLIC heatcover_testsupport GDAL::GDAL GTest::gtest)
target_compile_options(heatcover_robustness_support PRIVATE ${HEATCOVER_WARNINGS})
target_compile_definitions(heatcover_robustness_support PRIVATE
  HEATCOVER_BIN="$<TARGET_FILE:heatcover>" HEATCOVER_SAMPLES="${HEATCOVER_SAMPLES}")

foreach(t BadRasterTest BadVectorTest BadPlanInputTest BadModelRecordTest BadShardTest)
  heatcover_add_gtest(robustness_${t} SOURCES ${t}.cpp LIBS heatcover_robustness_support LABELS robustness
    FIXTURES haiti)
endforeach()
# Signals on multi-second commands and repeated whole trainings: long.
foreach(t SignalTest DeterminismTest)
  heatcover_add_gtest(robustness_${t} SOURCES ${t}.cpp LIBS heatcover_robustness_support LABELS robustness long
    FIXTURES haiti)
endforeach()
# A full disk (a tmpfs as root, a file-size limit otherwise), many writers on one record,
# signals during run: every command's outputs whole or absent.
heatcover_add_gtest(robustness_FaultTest SOURCES FaultTest.cpp LIBS heatcover_robustness_support
  LABELS robustness long FIXTURES haiti haiti-run)
