# Library unit tests: every tests/test_*.c is one executable and one ctest.
file(GLOB VISCODEA_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${VISCODEA_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${SUNDIALS_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE viscodea_static)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# Independent scipy implementation against the CLI on the presets
# (Debian's /usr/bin/python3 with python3-scipy and python3-pytest).
if(VISCODEA_BUILD_CLI)
  add_test(NAME scipy_reference
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_scipy_reference.py)
  set_tests_properties(scipy_reference PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea" TIMEOUT 300)
endif()
