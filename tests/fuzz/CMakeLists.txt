# Fuzz harnesses: every tests/fuzz/fuzz_NAME.c is one harness (see fuzz.h).
# Adding one is adding that file, its hand-written seed inputs in
# seeds/NAME/ and, optionally, a libFuzzer dictionary NAME.dict. Their
# inputs come from three folders per harness:
#   seeds/NAME/        written by hand, named for what they exercise;
#   corpus/NAME/       grown by libFuzzer and minimised (-merge=1), named by
#                      their SHA-1 (a longer `make fuzz` adds to it);
#   regressions/NAME/  inputs that once failed, named for the failure.
#
#  - VISCODEA_FUZZ=ON (clang, `make fuzz`): fuzz_NAME is a libFuzzer binary;
#    the whole build is instrumented by the CMAKE_C_FLAGS the Makefile gives.
#  - otherwise: fuzz_NAME_replay runs the harness once on each file of the
#    three folders that exist, as the ctest fuzz_replay_NAME (under ASan +
#    UBSan in `make asan`).
#
# The harnesses call the library's readers directly (bytes in): they link
# the static library, and see its internal headers (src/) for the trace's
# pieces.
file(GLOB VISCODEA_FUZZ_HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.c)

add_custom_target(fuzz_targets)
foreach(src ${VISCODEA_FUZZ_HARNESSES})
  get_filename_component(harness ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${harness})
  if(VISCODEA_FUZZ)
    add_executable(${harness} ${src})
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
    set(bin ${harness})
  else()
    add_executable(${harness}_replay ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay.c)
    set(bin ${harness}_replay)
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    foreach(kind corpus regressions)
      if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
        list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
      endif()
    endforeach()
    add_test(NAME fuzz_replay_${name} COMMAND ${bin} ${dirs})
  endif()
  target_compile_options(${bin} PRIVATE -Wall -Wextra)
  target_include_directories(${bin} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # mkstemp, pwrite, ftruncate, strnlen (POSIX.1-2008) on top of C11
  target_compile_definitions(${bin} PRIVATE _XOPEN_SOURCE=700)
  target_link_libraries(${bin} PRIVATE viscodea_static)
  add_dependencies(fuzz_targets ${bin})
endforeach()
