# placeholder until the CLI lands on main
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
