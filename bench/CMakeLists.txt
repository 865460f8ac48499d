find_package(benchmark REQUIRED)
file(GLOB IMBBOP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(imbbop_bench ${IMBBOP_BENCH_SOURCES})
target_link_libraries(imbbop_bench PRIVATE imbbop::sim imbbop::model imbbop::agent imbbop::experiment imbbop::env benchmark::benchmark benchmark::benchmark_main
                      imbbop_options)
