# Install rules: libraries, public headers, pkg-config file, CMake package,
# man pages and the Python binding. Included from the top-level CMakeLists.
include(CMakePackageConfigHelpers)

set(VISCODEA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/viscodea CACHE STRING
  "Where the CMake package files are installed, relative to the prefix")
# Where the Python package goes, relative to the prefix. Empty (the
# default): where Debian's python3 looks for that prefix, decided at
# install time (`cmake --install --prefix P` may differ from the configured
# one): lib/python3/dist-packages for /usr, lib/python3.X/dist-packages for
# any other (/usr/local: on Debian's sys.path; another: put it on
# PYTHONPATH). docs/python.md.
set(VISCODEA_PYTHON_SITE "" CACHE STRING
  "Where the Python package viscodea is installed, relative to the prefix (empty: Debian's python3's)")
mark_as_advanced(VISCODEA_CMAKE_DIR VISCODEA_PYTHON_SITE)

install(TARGETS viscodea viscodea_static EXPORT viscodeaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/viscodea
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${VISCODEA_GENERATED_INCLUDE}/viscodea/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/viscodea)

install(EXPORT viscodeaTargets NAMESPACE viscodea::
  FILE viscodeaTargets.cmake DESTINATION ${VISCODEA_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/viscodeaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/viscodeaConfig.cmake INSTALL_DESTINATION ${VISCODEA_CMAKE_DIR})
# 0.x: a new minor version may change the API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/viscodeaConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/viscodeaConfig.cmake ${PROJECT_BINARY_DIR}/viscodeaConfigVersion.cmake
  DESTINATION ${VISCODEA_CMAKE_DIR})

# Relative paths, so that cmake --install --prefix DIR needs no reconfigure.
function(viscodea_relative out from to)
  if(IS_ABSOLUTE "${to}")
    set(${out} "${to}" PARENT_SCOPE)
  else()
    file(RELATIVE_PATH rel "/prefix/${from}" "/prefix/${to}")
    if(rel STREQUAL "")
      set(rel ".")
    endif()
    set(${out} "${rel}" PARENT_SCOPE)
  endif()
endfunction()

viscodea_relative(VISCODEA_PC_TO_PREFIX "${CMAKE_INSTALL_LIBDIR}/pkgconfig" "")
string(REGEX REPLACE "/$" "" VISCODEA_PC_TO_PREFIX "${VISCODEA_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/viscodea.pc.in ${PROJECT_BINARY_DIR}/viscodea.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/viscodea.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The example configurations, data and programs (the presets the docs run).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
  PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)

# Man pages of the command-line tool, as docs/ provides them.
file(GLOB VISCODEA_MAN1 CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.1)
if(VISCODEA_MAN1)
  install(FILES ${VISCODEA_MAN1} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# Python binding: the package plus _paths.py telling it where the library
# is, relative to the package (the prefix can move).
set(VISCODEA_PYTHON_VERSION 3)
if(EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import sys; print('%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE VISCODEA_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _py_rc)
  if(NOT _py_rc EQUAL 0)
    set(VISCODEA_PYTHON_VERSION 3)
  endif()
endif()
install(CODE "
  set(_prefix \"\${CMAKE_INSTALL_PREFIX}\")
  if(NOT \"${VISCODEA_PYTHON_SITE}\" STREQUAL \"\")
    set(_py \"${VISCODEA_PYTHON_SITE}\")
  elseif(_prefix STREQUAL \"/usr\")
    set(_py lib/python3/dist-packages)
  else()
    set(_py lib/python${VISCODEA_PYTHON_VERSION}/dist-packages)
  endif()
  file(RELATIVE_PATH _rel \"\${_prefix}/\${_py}/viscodea\" \"\${_prefix}/${CMAKE_INSTALL_LIBDIR}\")
  file(WRITE \"${PROJECT_BINARY_DIR}/python/_paths.py\"
    \"# Written by cmake --install: the library directory, relative to this package.\\nLIBDIR = \\\"\${_rel}\\\"\\n\")
  file(INSTALL DESTINATION \"\${_prefix}/\${_py}\" TYPE DIRECTORY FILES \"${PROJECT_SOURCE_DIR}/python/viscodea\"
    PATTERN __pycache__ EXCLUDE PATTERN *.pyc EXCLUDE)
  file(INSTALL DESTINATION \"\${_prefix}/\${_py}/viscodea\" TYPE FILE FILES \"${PROJECT_BINARY_DIR}/python/_paths.py\")
")
