find_package(benchmark REQUIRED CONFIG)

# Google Benchmark programs (Release builds). Each compares like with like in one run.
function(cosk_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cosk::cosk benchmark::benchmark cosk_warnings)
  target_compile_definitions(${name} PRIVATE COSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COSK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

cosk_add_bench(bench_synth synth_bench.cpp)
cosk_add_bench(bench_segment segment_bench.cpp)
