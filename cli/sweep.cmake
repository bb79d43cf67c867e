# Sweep engine, stability curves (issue #5): a static library shared by the
# viscodea executable and the unit tests in tests/cli/. Included from
# cli/CMakeLists.txt.
find_package(OpenMP COMPONENTS C)
add_library(viscodea_cli_sweep STATIC
  ${CMAKE_CURRENT_LIST_DIR}/sweep_spec.c
  ${CMAKE_CURRENT_LIST_DIR}/sweep_engine.c
  ${CMAKE_CURRENT_LIST_DIR}/stability.c)
target_include_directories(viscodea_cli_sweep PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(viscodea_cli_sweep PUBLIC viscodea_static)
target_compile_options(viscodea_cli_sweep PRIVATE ${VISCODEA_WARNINGS})
if(OpenMP_C_FOUND)
  target_link_libraries(viscodea_cli_sweep PUBLIC OpenMP::OpenMP_C)
endif()

# The executable uses the engine; with -DVISCODEA_MPI=ON the same viscodea
# executable is built against MPI, and `mpirun -n N viscodea sweep ...`
# splits the cases over the ranks (cli/cmd_sweep.c).
if(TARGET viscodea_cli)
  # the stability figure, drawn with the shared plot helper (plot.c)
  target_sources(viscodea_cli PRIVATE ${CMAKE_CURRENT_LIST_DIR}/stability_plot.c)
  target_link_libraries(viscodea_cli PRIVATE viscodea_cli_sweep)
  if(VISCODEA_MPI)
    find_package(MPI REQUIRED COMPONENTS C)
    target_link_libraries(viscodea_cli PRIVATE MPI::MPI_C)
    target_compile_definitions(viscodea_cli PRIVATE VISCODEA_HAVE_MPI)
  endif()
endif()

# ---- tests: tests/cli/test_sweep.py; the MPI comparison in an MPI build -------
if(TARGET viscodea_cli AND VISCODEA_BUILD_TESTS)
  add_test(NAME cli_sweep
    COMMAND ${VISCODEA_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${CLI_TEST_DIR}/test_sweep.py)
  set_tests_properties(cli_sweep PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")
  if(VISCODEA_MPI)
    add_test(NAME cli_sweep_mpi COMMAND bash ${CLI_TEST_DIR}/test_sweep_mpi.sh ${MPIEXEC_EXECUTABLE})
    set_tests_properties(cli_sweep_mpi PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}" TIMEOUT 120)
  endif()
endif()
