# Google Benchmark programs

# ns per plant step with the plugins, beside bare mj_step on the same MJCF without them.
add_executable(nhms-bench-plant plant_step_bench.cc)
target_link_libraries(nhms-bench-plant PRIVATE nhms_plant benchmark::benchmark)
target_compile_definitions(nhms-bench-plant PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
