# Every test of the command-line tool, registered here (added from
# tests/CMakeLists.txt when the CLI is built):
#   - C unit tests of the CLI's pure functions (test_*.c), linked against
#     the CLI's code (viscodea_cli_core);
#   - one ctest per pytest file (test_*.py), pytest reporting each case;
#   - the shell checks of the command line (test_usage.sh) and, in an MPI
#     build, the sweep over ranks (test_sweep_mpi.sh).
# Debian's interpreter: the first python3 on PATH may lack numpy/pytest.
set(VISCODEA_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and pytest for the CLI tests")
set(CLI_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CLI_TEST_ENV
  VISCODEA=$<TARGET_FILE:viscodea_cli>
  VISCODEA_EXAMPLES=${PROJECT_SOURCE_DIR}/examples
  VISCODEA_DOCS=${PROJECT_SOURCE_DIR}/docs
  PYTHONDONTWRITEBYTECODE=1)

# C unit tests: the INI rewriter of `fit` and the exit map; the sweep's CSV.
foreach(name test_fit_units test_sweep_csv)
  add_executable(${name} ${CLI_TEST_DIR}/${name}.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE viscodea_cli_core)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  string(REGEX REPLACE "^test_" "cli_" test ${name})
  add_test(NAME ${test} COMMAND ${name})
endforeach()

add_test(NAME cli_usage COMMAND bash ${CLI_TEST_DIR}/test_usage.sh)
set_tests_properties(cli_usage PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")

# One ctest per pytest file: every tests/cli/test_*.py.
file(GLOB CLI_PYTESTS CONFIGURE_DEPENDS ${CLI_TEST_DIR}/test_*.py)
foreach(src ${CLI_PYTESTS})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "cli_" test ${stem})
  add_test(NAME ${test} COMMAND ${VISCODEA_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${src})
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")
endforeach()
# `viscodea paper` runs the whole study.
set_tests_properties(cli_paper cli_reproduce_paper PROPERTIES TIMEOUT 600)
# run, run --json -o, sweep, fit and the Python binding: the same cycles,
# bit for bit (the binding loads the build's library)
set_tests_properties(cli_output_independence PROPERTIES
  ENVIRONMENT "${CLI_TEST_ENV};VISCODEA_LIBRARY=$<TARGET_FILE:viscodea>")

if(VISCODEA_MPI)
  add_test(NAME cli_sweep_mpi COMMAND bash ${CLI_TEST_DIR}/test_sweep_mpi.sh ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_sweep_mpi PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}" TIMEOUT 120)
endif()
