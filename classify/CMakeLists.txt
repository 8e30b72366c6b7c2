# heatcover_classify: per-cell features (OpenCV), the SVM model, heat profiles, land cover.
add_library(heatcover_classify STATIC
  HeatProfile.cpp
)
target_link_libraries(heatcover_classify PUBLIC heatcover_geo heatcover_plan ${OpenCV_LIBS})
target_include_directories(heatcover_classify SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(heatcover_classify PRIVATE ${HEATCOVER_WARNINGS})
