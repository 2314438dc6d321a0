add_executable(rmdf_bench bench_construct.cpp)
target_link_libraries(rmdf_bench PRIVATE rmdf::core benchmark::benchmark)
target_compile_definitions(rmdf_bench PRIVATE RMDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
