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

# MCF skeleton vs CGAL's (CGAL is optional and used by this benchmark only).
cosk_add_bench(bench_skeleton skeleton_bench.cpp)
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(bench_skeleton PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_skeleton PRIVATE COSK_HAVE_CGAL CGAL_EIGEN3_ENABLED)
cosk_add_bench(bench_geodesics geodesics_bench.cpp)
# CGAL (optional, benchmarks only): CGAL's sdf_values beside the geodesic descriptors.
find_package(CGAL QUIET CONFIG)
if(CGAL_FOUND)
  target_compile_definitions(bench_geodesics PRIVATE COSK_HAVE_CGAL)
  target_link_libraries(bench_geodesics PRIVATE CGAL::CGAL)
endif()

# Descriptors; CGAL's SDF side by side when CGAL is installed (benchmarks only).
cosk_add_bench(bench_descriptors descriptors_bench.cpp)
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(bench_descriptors PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_descriptors PRIVATE COSK_WITH_CGAL)
endif()
cosk_add_bench(bench_family family_bench.cpp)
