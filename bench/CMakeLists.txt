add_executable(bench_run bench_run.c)
target_link_libraries(bench_run PRIVATE viscodea_static)
target_compile_options(bench_run PRIVATE -Wall -Wextra)

add_executable(bench_circular bench_circular.c)
target_link_libraries(bench_circular PRIVATE viscodea_static)
target_compile_options(bench_circular PRIVATE -Wall -Wextra)
