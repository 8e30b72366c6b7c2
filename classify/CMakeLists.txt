# heatcover_classify: per-cell features (OpenCV), the SVM model, heat profiles, land cover.
add_library(heatcover_classify STATIC
  HeatProfile.cpp
  Features.cpp
  Standardiser.cpp
  Svm.cpp
  Calibration.cpp
  Suggest.cpp
  ModelFile.cpp
  ClassMap.cpp
  Labels.cpp
  Footprints.cpp
  ChangeFeatures.cpp
  VhrFeatures.cpp
  LandCover.cpp
  CnnFeatures.cpp
  ClassesLayer.cpp
  CellsInput.cpp
  Report.cpp
  Classify.cpp
  ShardFeatures.cpp
)
target_link_libraries(heatcover_classify PUBLIC heatcover_geo heatcover_plan ${OpenCV_LIBS})
target_include_directories(heatcover_classify PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(heatcover_classify SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(heatcover_classify PRIVATE ${HEATCOVER_WARNINGS})

# The shipped tables (same content as the built-in copies in HeatProfile.cpp), installed
# next to the binary's share folder for users who want a starting point for their own.
install(FILES profiles/fire.csv profiles/flood.csv profiles/earthquake.csv profiles/damage.csv profiles/worldcover.csv
        DESTINATION share/heatcover/profiles)
