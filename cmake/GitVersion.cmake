# Run as a script (cmake -P) at every build: writes OUT from IN with the release and the
# commit (git describe of SOURCE_DIR), rewriting OUT only when its text changes, so a build
# with nothing new compiles nothing. Without git, outside a git checkout, or when git
# fails, the commit is empty and the version is the release alone. COMMIT, when given
# (-DHEATCOVER_COMMIT=... at configure time), is used as is.
if(NOT DEFINED COMMIT OR COMMIT STREQUAL "")
  set(COMMIT "")
  find_program(GIT_PROGRAM git)
  if(GIT_PROGRAM)
    # Only the checkout heatcover's sources are in, not one they happen to be copied into.
    execute_process(COMMAND "${GIT_PROGRAM}" -C "${SOURCE_DIR}" rev-parse --show-toplevel
                    OUTPUT_VARIABLE top RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(top "${top}" REALPATH)
    get_filename_component(src "${SOURCE_DIR}" REALPATH)
    if(rc EQUAL 0 AND top STREQUAL src)
      execute_process(COMMAND "${GIT_PROGRAM}" -C "${SOURCE_DIR}" describe --tags --always --dirty
                      OUTPUT_VARIABLE described RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(rc EQUAL 0)
        set(COMMIT "${described}")
      endif()
    endif()
  endif()
endif()
# The version every output carries: the release, then "+" and the commit unless the
# commit is the release's own tag (v0.1.0 or 0.1.0).
set(VERSION_STRING "${RELEASE}")
if(NOT COMMIT STREQUAL "" AND NOT COMMIT STREQUAL "v${RELEASE}" AND NOT COMMIT STREQUAL "${RELEASE}")
  set(VERSION_STRING "${RELEASE}+${COMMIT}")
endif()
configure_file("${IN}" "${OUT}" @ONLY)
