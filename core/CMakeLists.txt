# heatcover_core: what every module shares (errors, units, progress, atomic outputs).
# Depends on nothing but the standard library.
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
)
target_include_directories(heatcover_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(heatcover_core PRIVATE ${HEATCOVER_WARNINGS})
target_compile_definitions(heatcover_core PUBLIC HEATCOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(heatcover_core PUBLIC Threads::Threads)
