# libFuzzer targets for the parsers heatcover wrote itself. Build with clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DHEATCOVER_FUZZ=ON -DHEATCOVER_BUILD_TESTS=OFF
#   scripts/fuzz 60      # runs each target for 60 s
function(heatcover_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
endfunction()

heatcover_add_fuzzer(fuzz_units SOURCES FuzzUnits.cpp LIBS heatcover_core)
heatcover_add_fuzzer(fuzz_config_file SOURCES FuzzConfigFile.cpp LIBS heatcover_pipeline)
heatcover_add_fuzzer(fuzz_heat_profile SOURCES FuzzHeatProfile.cpp LIBS heatcover_classify)
heatcover_add_fuzzer(fuzz_routes_geojson SOURCES FuzzRoutesGeoJson.cpp LIBS heatcover_export)
heatcover_add_fuzzer(fuzz_top_instance SOURCES FuzzTopInstance.cpp LIBS heatcover_plan)
heatcover_add_fuzzer(fuzz_vehicle_profile SOURCES FuzzVehicleProfile.cpp LIBS heatcover_pipeline)
heatcover_add_fuzzer(fuzz_class_map SOURCES FuzzClassMap.cpp LIBS heatcover_classify)
heatcover_add_fuzzer(fuzz_grid_options SOURCES FuzzGridOptions.cpp LIBS heatcover_pipeline)
heatcover_add_fuzzer(fuzz_covered_track SOURCES FuzzCoveredTrack.cpp LIBS heatcover_pipeline)
heatcover_add_fuzzer(fuzz_resume_positions SOURCES FuzzResumePositions.cpp LIBS heatcover_pipeline)
heatcover_add_fuzzer(fuzz_threads SOURCES FuzzThreads.cpp LIBS heatcover_core)
heatcover_add_fuzzer(fuzz_sweep_width SOURCES FuzzSweepWidth.cpp LIBS heatcover_plan)
