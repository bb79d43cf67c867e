# Install rules: libraries, public headers, pkg-config file, CMake package,
# man pages and the Python binding. Included from the top-level CMakeLists.
include(CMakePackageConfigHelpers)

set(VISCODEA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/viscodea CACHE STRING
  "Where the CMake package files are installed, relative to the prefix")
# Debian's python3 reads /usr/lib/python3/dist-packages; for another prefix
# put PREFIX/<this> on PYTHONPATH (docs/library.md).
set(VISCODEA_PYTHON_DIR lib/python3/dist-packages CACHE STRING
  "Where the Python package viscodea is installed, relative to the prefix")
mark_as_advanced(VISCODEA_CMAKE_DIR VISCODEA_PYTHON_DIR)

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

# Man pages of the command-line tool, as docs/ provides them.
file(GLOB VISCODEA_MAN1 CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.1)
if(VISCODEA_MAN1)
  install(FILES ${VISCODEA_MAN1} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# Python binding: the package plus _paths.py telling it where the library is.
viscodea_relative(VISCODEA_PY_TO_LIBDIR "${VISCODEA_PYTHON_DIR}/viscodea" "${CMAKE_INSTALL_LIBDIR}")
file(WRITE ${PROJECT_BINARY_DIR}/python/_paths.py
  "# Written by cmake --install: the library directory, relative to this package.\n"
  "LIBDIR = \"${VISCODEA_PY_TO_LIBDIR}\"\n")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/viscodea DESTINATION ${VISCODEA_PYTHON_DIR}
  PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/python/_paths.py DESTINATION ${VISCODEA_PYTHON_DIR}/viscodea)
