# heatcover_core: what every module shares (errors, units, progress, atomic outputs).
# Depends on nothing but the standard library.
# core/Version.cpp is written at every build (cmake/GitVersion.cmake), and changes only when
# the commit does, so that `heatcover --version` and the outputs name the commit built.
set(HEATCOVER_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/core/Version.cpp)
add_custom_target(heatcover_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DRELEASE=${PROJECT_VERSION}
          "-DCOMMIT=${HEATCOVER_COMMIT}" -DIN=${CMAKE_CURRENT_SOURCE_DIR}/Version.cpp.in
          -DOUT=${HEATCOVER_VERSION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/GitVersion.cmake
  BYPRODUCTS ${HEATCOVER_VERSION_CPP}
  COMMENT "" VERBATIM)
add_library(heatcover_core STATIC
  Error.cpp
  ErrorContext.cpp
  Units.cpp
  Text.cpp
  Progress.cpp
  AtomicOutput.cpp
  CheckedFile.cpp
  OutputBatch.cpp
  Cancel.cpp
  Log.cpp
  Threads.cpp
  ${HEATCOVER_VERSION_CPP}
)
target_include_directories(heatcover_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(heatcover_core PRIVATE ${HEATCOVER_WARNINGS})
add_dependencies(heatcover_core heatcover_version_source)
# The release alone (core/Version.hpp has the commit too).
target_compile_definitions(heatcover_core PUBLIC HEATCOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(heatcover_core PUBLIC Threads::Threads)
