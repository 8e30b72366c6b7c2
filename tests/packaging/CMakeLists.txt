# The Debian package: CPack of the built tree, installed with dpkg into a clean root of its
# own and used from there (package_test.py). Needs cpack, dpkg and man (Debian 12 has them).
add_test(NAME Package.InstallsAndRuns
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/package_test.py ${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package-work ${HEATCOVER_FIXTURE_DIR}/haiti/heat.tif)
set_tests_properties(Package.InstallsAndRuns PROPERTIES LABELS "integration;packaging"
  FIXTURES_REQUIRED haiti TIMEOUT ${HEATCOVER_TEST_TIMEOUT_S} COST 800)
