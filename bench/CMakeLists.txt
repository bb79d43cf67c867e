add_executable(bench_run bench_run.c)
target_link_libraries(bench_run PRIVATE viscodea_static)
target_compile_options(bench_run PRIVATE -Wall -Wextra)

add_executable(bench_circular bench_circular.c)
target_link_libraries(bench_circular PRIVATE viscodea_static)
target_compile_options(bench_circular PRIVATE -Wall -Wextra)

add_executable(bench_fit bench_fit.c)
target_link_libraries(bench_fit PRIVATE viscodea_static)
target_compile_options(bench_fit PRIVATE -Wall -Wextra)

# Not a timing: the statistical check of the fit's standard errors and
# intervals over many noise realisations (docs/fit.md), too slow for ctest.
add_executable(fit_calibration fit_calibration.c)
target_link_libraries(fit_calibration PRIVATE viscodea_static)
target_compile_options(fit_calibration PRIVATE -Wall -Wextra)

# The stiffness criterion of method = auto: explicit against BDF (docs/numerics.md).
add_executable(bench_stiffness bench_stiffness.c)
target_link_libraries(bench_stiffness PRIVATE viscodea_static)
target_compile_options(bench_stiffness PRIVATE -Wall -Wextra)

# Whole-process times of the command-line tool (start-up, run --json, the joint fit).
add_executable(bench_cli bench_cli.c)
target_compile_options(bench_cli PRIVATE -Wall -Wextra)

# The frequency response: the seed's actuator with inertia, homogeneous and circular (docs/dynamics.md).
add_executable(bench_response bench_response.c)
target_link_libraries(bench_response PRIVATE viscodea_static)
target_compile_options(bench_response PRIVATE -Wall -Wextra)
