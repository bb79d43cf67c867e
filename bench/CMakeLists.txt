add_executable(bench_run bench_run.c)
target_link_libraries(bench_run PRIVATE viscodea_static)
target_compile_options(bench_run PRIVATE -Wall -Wextra)
