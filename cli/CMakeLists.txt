# The viscodea command-line tool: build/viscodea. Grouped by what the code
# does:
#   main.c, cli.c    the command table (COMMAND_TABLE in main.c), exit
#                    statuses, messages
#   commands/        one file per single-file command (run, stability, response)
#   fit/ sweep/ paper/  one folder per command of several files
#   io/              the option parser, JSON, CSV, the text report, atomic files
#   plot/            the plot helper (PLplot) and one file per figure
# Every file but main.c is the static library viscodea_cli_core, which the
# CLI's unit tests (tests/cli/) link too. The tests of the tool are
# registered in tests/cli/CMakeLists.txt.
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

add_library(viscodea_cli_core STATIC
  cli.c
  commands/cmd_run.c
  commands/cmd_stability.c
  commands/cmd_response.c
  fit/cmd_fit.c
  fit/fit_data.c
  fit/fit_report.c
  fit/fit_state.c
  sweep/cmd_sweep.c
  sweep/sweep_csv.c
  paper/cmd_paper.c
  paper/figures.c
  io/args.c
  io/atomic_file.c
  io/csv_out.c
  io/json_out.c
  io/plausible.c
  io/progress.c
  io/report.c
  plot/plot.c
  plot/plplot_dl.c
  plot/figures.c
  plot/run_plot.c
  plot/stability_plot.c
  plot/sweep_plot.c
  plot/response_plot.c)
target_include_directories(viscodea_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(viscodea_cli_core PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# mkstemp, fsync, fchmod (POSIX.1-2008) and realpath (its XSI part) on top of C11.
target_compile_definitions(viscodea_cli_core PUBLIC _XOPEN_SOURCE=700)
if(DEFINED VISCODEA_WARNINGS)
  target_compile_options(viscodea_cli_core PRIVATE ${VISCODEA_WARNINGS})
else()
  target_compile_options(viscodea_cli_core PRIVATE -Wall -Wextra -Wpedantic)
endif()
target_link_libraries(viscodea_cli_core PUBLIC viscodea_static PkgConfig::CJSON ${CMAKE_DL_LIBS})
# PLplot is not linked: plot/plplot_dl.c loads it (dlopen) when the first
# plot is asked for, by its soname, read here from the library's file. Its
# headers only are used at build time.
target_include_directories(viscodea_cli_core PRIVATE ${PLPLOT_INCLUDE_DIRS})
target_compile_options(viscodea_cli_core PRIVATE ${PLPLOT_CFLAGS_OTHER})
set(VISCODEA_PLPLOT_SONAME "")
foreach(lib IN LISTS PLPLOT_LINK_LIBRARIES)
  if(lib MATCHES "libplplot\\.so" AND CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${lib} OUTPUT_VARIABLE dump ERROR_QUIET)
    if(dump MATCHES "SONAME[ \t]+([^ \t\r\n]+)")
      set(VISCODEA_PLPLOT_SONAME "${CMAKE_MATCH_1}")
    endif()
  endif()
endforeach()
if(VISCODEA_PLPLOT_SONAME STREQUAL "")
  message(FATAL_ERROR "cannot read the soname of PLplot's library (${PLPLOT_LINK_LIBRARIES})")
endif()
set_source_files_properties(plot/plplot_dl.c PROPERTIES COMPILE_DEFINITIONS CLI_PLPLOT_SONAME="${VISCODEA_PLPLOT_SONAME}")
# With -DVISCODEA_MPI=ON the same viscodea executable is built against MPI,
# and `mpirun -n N viscodea sweep ...` splits the cases over the ranks
# (sweep/cmd_sweep.c).
if(VISCODEA_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(viscodea_cli_core PUBLIC MPI::MPI_C)
  target_compile_definitions(viscodea_cli_core PRIVATE VISCODEA_HAVE_MPI)
endif()

add_executable(viscodea_cli main.c)
# The library target is already called viscodea; the program keeps the name.
set_target_properties(viscodea_cli PROPERTIES
  OUTPUT_NAME viscodea
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  C_STANDARD 11
  C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(viscodea_cli PRIVATE ${VISCODEA_WARNINGS})
target_link_libraries(viscodea_cli PRIVATE viscodea_cli_core)
# (the man page is installed with the others: cmake/viscodeaInstall.cmake)
install(TARGETS viscodea_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
