# heatcover's outputs, Processing provider and QGIS project in real QGIS (headless), one
# Python program over one Haiti run. Label `qgis`; fails (does not skip) without QGIS, which
# scripts/install-deps installs. Debian's QGIS bindings are for Debian's python3.
find_program(HEATCOVER_QGIS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HEATCOVER_QGIS_PYTHON)
  set(HEATCOVER_QGIS_PYTHON python3)
endif()
add_test(NAME QgisOutputs
  COMMAND ${HEATCOVER_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/qgis_test.py
          $<TARGET_FILE:heatcover> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/qgis-work
          ${CMAKE_CURRENT_BINARY_DIR}/qgis-work-layout.png)
# COST: started among the first (ctest runs costlier tests first when it has no timings yet).
set_tests_properties(QgisOutputs PROPERTIES LABELS "qgis;long" TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S}
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen" COST 900)
