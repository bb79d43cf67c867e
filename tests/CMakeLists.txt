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
# the shooting tests with inertia: 3.3 s normally, some 25 times that under
# `make asan`; a time limit that catches a run-away, not a slow machine
set_tests_properties(test_fl_dynamics PROPERTIES TIMEOUT 300)
# the fit on several threads reads examples/fit/joint.ini and its data
target_compile_definitions(test_fit_jobs PRIVATE VISCODEA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Independent scipy implementation against the CLI on the presets
# (Debian's /usr/bin/python3 with python3-scipy and python3-pytest).
if(VISCODEA_BUILD_CLI)
  add_test(NAME scipy_reference
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_scipy_reference.py)
  set_tests_properties(scipy_reference PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea" TIMEOUT 300)
  # Event location between the waveform's kinks, either integrator, against
  # an independent scipy solution.
  add_test(NAME events_scipy
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_events_scipy.py)
  set_tests_properties(events_scipy PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)
  # the undamped membrane with inertia against Sheng et al. 2014, eq. 20 (scipy)
  add_test(NAME sheng_scipy
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_sheng_scipy.py)
  set_tests_properties(sheng_scipy PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)
  # every spring law, one multi-branch case each, against the same reference
  add_test(NAME scipy_laws
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_scipy_laws.py)
  set_tests_properties(scipy_laws PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea" TIMEOUT 600)
  # finite-linear branches with an Arruda-Boyce equilibrium, the same reference
  add_test(NAME scipy_finite_linear
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_scipy_finite_linear.py)
  set_tests_properties(scipy_finite_linear PROPERTIES
    ENVIRONMENT "VISCODEA_BIN=${CMAKE_BINARY_DIR}/viscodea;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
endif()

# The tests of the command-line tool: tests/cli/CMakeLists.txt.
if(TARGET viscodea_cli)
  add_subdirectory(cli)
endif()

# ---- the library as a product (docs/library.md) ------------------------------
# Python binding (python/) over the build tree's shared library.
add_test(NAME python_binding
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(python_binding PROPERTIES TIMEOUT 900 ENVIRONMENT
  "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;VISCODEA_LIBRARY=$<TARGET_FILE:viscodea>;PYTHONDONTWRITEBYTECODE=1;VISCODEA_EXAMPLES=${PROJECT_SOURCE_DIR}/examples;VISCODEA_BIN=$<$<TARGET_EXISTS:viscodea_cli>:$<TARGET_FILE:viscodea_cli>>")
# cmake --install into a temporary prefix; examples/api/*.c built against it
# with pkg-config and with a CMake project, run and checked; Python from there.
add_test(NAME install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 600)
# The API reference builds without a warning: every public symbol documented.
if(DOXYGEN_EXECUTABLE)
  add_test(NAME api_docs COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
endif()

# Circular actuator against an independent scipy shooting solution of the
# radial ODE (strain, pull-in and wrinkling voltages).
if(EXISTS /usr/bin/python3)
  add_test(NAME circular_shooting
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/circular_shooting.py $<TARGET_FILE:viscodea>)
endif()

# Fuzz harnesses (tests/fuzz/): replayed on their corpus as ctests here,
# libFuzzer binaries with -DVISCODEA_FUZZ=ON (`make fuzz`).
if(VISCODEA_BUILD_CLI)
  add_subdirectory(fuzz)
endif()
