# What the Debian package holds beside the binary and the profiles (docs/install.md): man
# pages and bash completion generated from the built binary's --help, the QGIS Processing
# provider, the README and the changelog; and the CPack settings (scripts/package).
include(GNUInstallDirs)

# Completion and man pages are remade whenever the binary is.
set(HEATCOVER_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/heatcover.bash)
add_custom_command(OUTPUT ${HEATCOVER_COMPLETION}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bash_completion.py $<TARGET_FILE:heatcover>
          ${HEATCOVER_COMPLETION}
  DEPENDS heatcover ${CMAKE_CURRENT_SOURCE_DIR}/bash_completion.py
  COMMENT "bash completion from heatcover --help" VERBATIM)
set(outputs ${HEATCOVER_COMPLETION})

find_program(HELP2MAN_PROGRAM help2man)
set(HEATCOVER_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
if(HELP2MAN_PROGRAM)
  file(GLOB man_includes ${CMAKE_CURRENT_SOURCE_DIR}/man/*.h2m)
  add_custom_command(OUTPUT ${HEATCOVER_MAN_DIR}/heatcover.1.gz
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${HEATCOVER_MAN_DIR}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make-man $<TARGET_FILE:heatcover> ${HEATCOVER_MAN_DIR}
    DEPENDS heatcover ${CMAKE_CURRENT_SOURCE_DIR}/make-man ${man_includes}
    COMMENT "man pages from heatcover --help (help2man)" VERBATIM)
  list(APPEND outputs ${HEATCOVER_MAN_DIR}/heatcover.1.gz)
  install(DIRECTORY ${HEATCOVER_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man pages (scripts/install-deps installs it)")
endif()
add_custom_target(heatcover_docs ALL DEPENDS ${outputs})

install(FILES ${HEATCOVER_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME heatcover)
# Where QGIS on Debian looks for plugins beside its own (QgsApplication::pkgDataPath()).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/qgis/heatcover_provider
        DESTINATION ${CMAKE_INSTALL_DATADIR}/qgis/python/plugins
        PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- the Debian package (cpack -G DEB, scripts/package) -----------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME heatcover)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR heatcover)
set(CPACK_PACKAGE_CONTACT "heatcover <heatcover@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "UAV coverage missions over disaster heat maps")
set(CPACK_PACKAGE_DESCRIPTION
  "heatcover tiles georeferenced imagery into cells, classifies them into a heat map,\n"
  "plans routes for a fleet of UAVs over it and exports them for QGIS and the ground\n"
  "stations (KML, GPX, QGroundControl .plan, Mission Planner .waypoints, GeoPackage).\n"
  "Includes man pages, bash completion and a QGIS Processing provider.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # heatcover_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from dpkg-shlibdeps on the binary
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qgis, python3-qgis, gdal-bin")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/prerm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
