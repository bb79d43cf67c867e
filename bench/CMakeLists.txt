add_executable(bench_run bench_run.c)
target_link_libraries(bench_run PRIVATE viscodea_static)
target_compile_options(bench_run PRIVATE -Wall -Wextra)

add_executable(bench_fit bench_fit.c)
target_link_libraries(bench_fit PRIVATE viscodea_static)
target_compile_options(bench_fit PRIVATE -Wall -Wextra)
