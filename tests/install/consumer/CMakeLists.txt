# A project outside viscodea that uses its installed CMake package:
#   cmake -S . -B b -DCMAKE_PREFIX_PATH=PREFIX -DEXAMPLES_DIR=.../examples/api
# Builds every examples/api/*.c twice: against viscodea::viscodea (shared)
# and viscodea::viscodea_static.
cmake_minimum_required(VERSION 3.18)
project(viscodea_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_EXTENSIONS OFF)

find_package(viscodea 0.1 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB examples ${EXAMPLES_DIR}/*.c)
if(NOT examples)
  message(FATAL_ERROR "no examples in '${EXAMPLES_DIR}'")
endif()
foreach(src ${examples})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name}_shared ${src})
  target_link_libraries(${name}_shared PRIVATE viscodea::viscodea Threads::Threads)
  add_executable(${name}_static ${src})
  target_link_libraries(${name}_static PRIVATE viscodea::viscodea_static Threads::Threads)
  target_compile_options(${name}_shared PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_compile_options(${name}_static PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
