# The API reference: `cmake --build build --target docs` runs Doxygen over the public headers
# (docs/Doxyfile.in) into build/docs/html. Any Doxygen warning fails the target, so a broken
# header comment is caught where it is written (CI builds this target).
find_package(Doxygen QUIET)
set(WALKMATE_DOCS_OUTPUT "${PROJECT_BINARY_DIR}/docs")
if(DOXYGEN_EXECUTABLE)
  configure_file("${PROJECT_SOURCE_DIR}/docs/Doxyfile.in" "${WALKMATE_DOCS_OUTPUT}/Doxyfile" @ONLY)
  add_custom_target(docs
    COMMAND "${DOXYGEN_EXECUTABLE}" "${WALKMATE_DOCS_OUTPUT}/Doxyfile"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Doxygen: API reference in ${WALKMATE_DOCS_OUTPUT}/html (warnings are errors)"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND "${CMAKE_COMMAND}" -E echo "docs: doxygen not found (scripts/install-deps.sh installs it)"
    COMMAND "${CMAKE_COMMAND}" -E false
    VERBATIM)
endif()
