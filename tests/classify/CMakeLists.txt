# Tests of classify/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(classify_tests
  SOURCES HeatProfileTest.cpp FeaturesTest.cpp SvmTest.cpp ModelFileTest.cpp LabelsTest.cpp LandCoverTest.cpp
          CellsInputTest.cpp CalibrationTest.cpp ClassMapTest.cpp FootprintsTest.cpp
          ChangeFeaturesTest.cpp VhrFeaturesTest.cpp
  LIBS heatcover_classify heatcover_testsupport
  LABELS unit)

# classify() on the real Haiti sample: accuracy floors, grid, labels kept, nothing written on error.
heatcover_add_gtest(classify_integration_tests
  SOURCES ClassifyTest.cpp SuggestLoopTest.cpp FootprintsJoplinTest.cpp
  LIBS heatcover_classify
  LABELS integration long)
# The VHR scenes are used from ../shared beside the source tree (never copied: Joplin is
# non-commercial); HEATCOVER_SHARED_IMAGERY in the environment overrides the place.
target_compile_definitions(classify_integration_tests PRIVATE
  HEATCOVER_SHARED_IMAGERY="${CMAKE_SOURCE_DIR}/../shared/data/imagery")

# --cnn is tested with a tiny ONNX network built at test time by Debian's python3-onnx.
# Debian's interpreter is preferred (a python3 earlier on PATH may lack the module).
set(HEATCOVER_PYTHON_ONNX "")
foreach(py /usr/bin/python3 python3)
  find_program(_py NAMES ${py} NO_CACHE)
  if(_py)
    execute_process(COMMAND ${_py} -c "import onnx, numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(HEATCOVER_PYTHON_ONNX ${_py})
      break()
    endif()
  endif()
  unset(_py)
endforeach()
if(HEATCOVER_PYTHON_ONNX)
  heatcover_add_gtest(classify_cnn_tests
    SOURCES CnnFeaturesTest.cpp
    LIBS heatcover_classify heatcover_testsupport
    LABELS integration long)
  target_compile_definitions(classify_cnn_tests PRIVATE HEATCOVER_PYTHON_ONNX="${HEATCOVER_PYTHON_ONNX}")
else()
  message(STATUS "classify: python3 with onnx not found (apt-get install python3-onnx): the --cnn tests are not built")
endif()
