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

# Circular actuator against an independent scipy shooting solution of the
# radial ODE (strain, pull-in and wrinkling voltages).
if(EXISTS /usr/bin/python3)
  add_test(NAME circular_shooting
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/circular_shooting.py $<TARGET_FILE:viscodea>)
endif()
