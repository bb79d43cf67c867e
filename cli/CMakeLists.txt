# The viscodea command-line tool: build/viscodea.
#
# Commands are cli/cmd_NAME.c, found by the glob below, and one line each in
# COMMAND_TABLE (cli/main.c).
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

file(GLOB VISCODEA_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.c)

add_executable(viscodea_cli
  main.c
  cli.c
  atomic_file.c
  csv_out.c
  fit_data.c
  fit_ini.c
  fit_report.c
  figures.c
  json_out.c
  plot.c
  report.c
  args.c
  ${VISCODEA_CLI_COMMANDS})
# The library target is already called viscodea; the program keeps the name.
set_target_properties(viscodea_cli PROPERTIES
  OUTPUT_NAME viscodea
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  C_STANDARD 11
  C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
# mkstemp, fsync, fchmod (POSIX.1-2008) and realpath (its XSI part) on top of C11.
target_compile_definitions(viscodea_cli PRIVATE _XOPEN_SOURCE=700)
if(DEFINED VISCODEA_WARNINGS)
  target_compile_options(viscodea_cli PRIVATE ${VISCODEA_WARNINGS})
else()
  target_compile_options(viscodea_cli PRIVATE -Wall -Wextra -Wpedantic)
endif()
target_link_libraries(viscodea_cli PRIVATE viscodea_static PkgConfig::CJSON PkgConfig::PLPLOT)
install(TARGETS viscodea_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/viscodea.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# the figures of run --plot and sweep --plot (plot.c draws them)
target_sources(viscodea_cli PRIVATE run_plot.c sweep_plot.c response_plot.c)

# ---- tests of the tool (tests/cli/) ------------------------------------------
if(VISCODEA_BUILD_TESTS)
  # The top level calls enable_testing() after add_subdirectory(cli); without
  # it here, this directory's tests would never reach ctest.
  enable_testing()
  set(CLI_TEST_DIR ${PROJECT_SOURCE_DIR}/tests/cli)
  # Debian's interpreter: the first python3 on PATH may lack numpy/pytest.
  set(VISCODEA_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and pytest for the CLI tests")
  set(CLI_TEST_ENV
    VISCODEA=$<TARGET_FILE:viscodea_cli>
    VISCODEA_EXAMPLES=${PROJECT_SOURCE_DIR}/examples
    VISCODEA_DOCS=${PROJECT_SOURCE_DIR}/docs
    PYTHONDONTWRITEBYTECODE=1)

  # The CLI's pure functions (the INI rewriter of `fit`, the exit map), in C.
  add_executable(test_fit_units ${CLI_TEST_DIR}/test_fit_units.c fit_ini.c cli.c)
  target_include_directories(test_fit_units PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_fit_units PRIVATE viscodea_static)
  target_compile_options(test_fit_units PRIVATE -Wall -Wextra)
  add_test(NAME cli_fit_units COMMAND test_fit_units)

  add_test(NAME cli_usage COMMAND bash ${CLI_TEST_DIR}/test_usage.sh)
  set_tests_properties(cli_usage PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")

  # One ctest per pytest file; pytest reports each case inside it.
  foreach(name errors outputs atomic presets waveforms paper plot fit circular laws response)
    add_test(NAME cli_${name}
      COMMAND ${VISCODEA_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${CLI_TEST_DIR}/test_${name}.py)
    set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")
  endforeach()
  # run, run --json -o, sweep, fit and the Python binding: the same cycles, bit for bit
  add_test(NAME cli_output_independence
    COMMAND ${VISCODEA_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${CLI_TEST_DIR}/test_output_independence.py)
  set_tests_properties(cli_output_independence PROPERTIES
    ENVIRONMENT "${CLI_TEST_ENV};VISCODEA_LIBRARY=$<TARGET_FILE:viscodea>")
endif()

# ---- sweeps and stability curves (cli/sweep.cmake) ---------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
