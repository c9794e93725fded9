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
endif()
# io: our readers vs OpenMesh's on the same files; validation and mesh_info scaling.
cosk_add_bench(bench_io io_bench.cpp)
target_link_libraries(bench_io PRIVATE OpenMeshCore)
