cmake_minimum_required(VERSION 3.18)
project(viscodea VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VISCODEA_BUILD_CLI "Build the viscodea command-line tool" ON)
option(VISCODEA_BUILD_TESTS "Build the tests" ON)
option(VISCODEA_MPI "Build the MPI-parallel sweep" OFF)
option(VISCODEA_FUZZ "Build the tests/fuzz harnesses as libFuzzer binaries (clang; see make fuzz)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
find_package(Threads REQUIRED)
find_library(SUNDIALS_CVODES_LIB sundials_cvodes REQUIRED)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial REQUIRED)
find_path(SUNDIALS_INCLUDE_DIR cvodes/cvodes.h REQUIRED)

set(VISCODEA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wundef)

# ---- library: sources by concern (physics / numerics / results) ----------
set(VISCODEA_SOURCES
  src/status.c
  src/config.c
  src/input.c
  src/ini.c
  src/ini_rewrite.c
  src/fit_data.c
  src/table.c
  src/spring.c
  src/spring_gent.c
  src/spring_invariant.c
  src/spring_ogden.c
  src/branch_fl.c
  src/homog.c
  src/equilibrium.c
  src/waveform.c
  src/system_homog.c
  src/system_inertial.c
  src/circular.c
  src/system_circular.c
  src/system_circular_dyn.c
  src/integrator.c
  src/integ_rk.c
  src/integ_cvode.c
  src/driver.c
  src/tracker.c
  src/steady.c
  src/response.c
  src/variational.c
  src/quasistatic.c
  src/run.c
  src/fit.c
  src/schema.c
  src/sweep.c
  src/paper.c
  src/paper_figures.c
  src/paper_report.c
  src/paper_text.c
  src/stability.c
  src/config_alloc.c)

# The version macros of the public header, from project(VERSION): an
# installed header of the build tree (include/viscodea/version.h.in).
set(VISCODEA_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/include)
configure_file(include/viscodea/version.h.in ${VISCODEA_GENERATED_INCLUDE}/viscodea/version.h @ONLY)

add_library(viscodea_obj OBJECT ${VISCODEA_SOURCES})
target_include_directories(viscodea_obj PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VISCODEA_GENERATED_INCLUDE}>
  PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_compile_definitions(viscodea_obj PRIVATE VISCODEA_BUILDING)
target_compile_options(viscodea_obj PRIVATE ${VISCODEA_WARNINGS})
set_target_properties(viscodea_obj PROPERTIES C_VISIBILITY_PRESET hidden)
set(VISCODEA_LINK ${SUNDIALS_CVODES_LIB} ${SUNDIALS_NVECSERIAL_LIB} GSL::gsl GSL::gslcblas Threads::Threads m)

add_library(viscodea SHARED $<TARGET_OBJECTS:viscodea_obj>)
target_include_directories(viscodea PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VISCODEA_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(viscodea PRIVATE ${VISCODEA_LINK})
# While the major version is 0 a new minor version may break the ABI, so
# the soname carries both: libviscodea.so.0.1 (from 1.0 on, MAJOR alone).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(VISCODEA_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(VISCODEA_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(viscodea PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${VISCODEA_SOVERSION}
  C_VISIBILITY_PRESET hidden)

add_library(viscodea_static STATIC $<TARGET_OBJECTS:viscodea_obj>)
target_include_directories(viscodea_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VISCODEA_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# In the build tree (the CLI, the tests, the benchmarks) GSL and SUNDIALS are
# linked from their static archives when they exist (Debian's -dev packages
# ship them): a process then does not load and relocate three more shared
# libraries at start, ~0.5 M instructions, 1-2 ms of `viscodea run --json`
# (README, "Performance"). The installed static library's users link the
# shared ones, as the shared library does.
set(VISCODEA_LINK_BUILD ${VISCODEA_LINK})
find_library(VISCODEA_GSL_A NAMES libgsl.a)
find_library(VISCODEA_GSLCBLAS_A NAMES libgslcblas.a)
find_library(VISCODEA_CVODES_A NAMES libsundials_cvodes.a)
find_library(VISCODEA_NVECSERIAL_A NAMES libsundials_nvecserial.a)
option(VISCODEA_STATIC_DEPS "link GSL and SUNDIALS statically into the build tree's programs" ON)
if(VISCODEA_STATIC_DEPS AND VISCODEA_GSL_A AND VISCODEA_GSLCBLAS_A AND VISCODEA_CVODES_A AND VISCODEA_NVECSERIAL_A)
  set(VISCODEA_LINK_BUILD ${VISCODEA_CVODES_A} ${VISCODEA_NVECSERIAL_A} ${VISCODEA_GSL_A} ${VISCODEA_GSLCBLAS_A}
      Threads::Threads m)
endif()
target_link_libraries(viscodea_static PUBLIC "$<BUILD_INTERFACE:${VISCODEA_LINK_BUILD}>"
                                             "$<INSTALL_INTERFACE:${VISCODEA_LINK}>")
set_target_properties(viscodea_static PROPERTIES OUTPUT_NAME viscodea)

# ---- install: libraries, headers, viscodea.pc, CMake package, Python ----
include(cmake/viscodeaInstall.cmake)
include(cmake/viscodeaDocs.cmake)

if(VISCODEA_BUILD_TESTS)
  enable_testing()
endif()

# ---- command-line tool ----------------------------------------------------
if(VISCODEA_BUILD_CLI)
  add_subdirectory(cli)
endif()

# ---- generated documents (docs/output.md) ------------------------------------
add_subdirectory(tools)

# ---- tests and benchmarks -------------------------------------------------
if(VISCODEA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
