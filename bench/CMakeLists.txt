# bench/: Google Benchmark programs (not part of the test suite). See bench/README.md.
add_executable(bench_kernel bench_kernel.cpp ${PROJECT_SOURCE_DIR}/solver/tests/random_models.cpp)
target_link_libraries(bench_kernel PRIVATE heavesim_solver benchmark::benchmark)
