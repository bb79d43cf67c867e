# API reference with Doxygen (Debian: doxygen): the target `docs` writes
# build/docs/api/html/index.html. Warnings are errors (docs/Doxyfile.in), and
# the test api_docs runs it so that an undocumented public symbol fails.
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  set(VISCODEA_DOXYGEN_OUT ${PROJECT_BINARY_DIR}/docs/api)
  file(MAKE_DIRECTORY ${VISCODEA_DOXYGEN_OUT})
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/docs
    COMMENT "API reference: ${VISCODEA_DOXYGEN_OUT}/html/index.html"
    VERBATIM)
else()
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: apt-get install doxygen" COMMAND false)
endif()
