# Google Benchmark programs: speed is measured here, never in unit tests.

find_package(benchmark REQUIRED)

add_executable(saltbed_bench_bed bench_bed.cpp)
target_link_libraries(saltbed_bench_bed PRIVATE saltbed::core saltbed::compile_options
                      benchmark::benchmark benchmark::benchmark_main)

add_executable(saltbed_bench_forces bench_forces.cpp)
target_link_libraries(saltbed_bench_forces PRIVATE saltbed::core saltbed::compile_options
                      benchmark::benchmark benchmark::benchmark_main)

add_executable(saltbed_bench_saltation bench_saltation.cpp)
target_link_libraries(saltbed_bench_saltation PRIVATE saltbed::core saltbed::support saltbed::compile_options
                      benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(saltbed_bench_saltation PRIVATE
                           SALTBED_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
