find_package(benchmark REQUIRED CONFIG)
# CGAL is optional and used by benchmarks only: the peers' implementations side by side.
find_package(CGAL QUIET CONFIG)

# Google Benchmark programs (Release builds). Each compares like with like in one run.
function(cosk_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cosk::cosk benchmark::benchmark cosk_warnings)
  target_compile_definitions(${name} PRIVATE COSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COSK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

cosk_add_bench(bench_synth synth_bench.cpp)

# MCF skeleton vs CGAL's extract_mean_curvature_flow_skeleton.
cosk_add_bench(bench_skeleton skeleton_bench.cpp)
# Geodesic descriptors (AGD, GB, SC) and the heat method.
cosk_add_bench(bench_geodesics geodesics_bench.cpp)
# All descriptors; CGAL's sdf_values side by side.
cosk_add_bench(bench_descriptors descriptors_bench.cpp)
if(CGAL_FOUND)
  target_link_libraries(bench_skeleton PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_skeleton PRIVATE COSK_HAVE_CGAL CGAL_EIGEN3_ENABLED)
  target_link_libraries(bench_geodesics PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_geodesics PRIVATE COSK_HAVE_CGAL)
  target_link_libraries(bench_descriptors PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_descriptors PRIVATE COSK_WITH_CGAL)
endif()

# Family clustering at 2k, 20k, 100k edges.
cosk_add_bench(bench_family family_bench.cpp)
# io: our readers vs OpenMesh's on the same files; validation and mesh_info scaling.
cosk_add_bench(bench_io io_bench.cpp)
target_link_libraries(bench_io PRIVATE OpenMeshCore)
cosk_add_bench(bench_skeleton_contraction skeleton_contraction_bench.cpp)

# Skeleton quality report on given meshes (a measurement tool, not a timing benchmark).
add_executable(skeleton_quality skeleton_quality.cpp)
target_link_libraries(skeleton_quality PRIVATE cosk::cosk cosk_warnings)
set_target_properties(skeleton_quality PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
cosk_add_bench(bench_segment segment_bench.cpp)

# The whole pipeline: sequential reference vs flow graph, 1..N threads, 4..64 shapes.
cosk_add_bench(bench_pipeline pipeline_bench.cpp)

# Report: the rasteriser, PNG encoding and the 2-D embedding, at 1 and 2 threads.
cosk_add_bench(bench_report report_bench.cpp)
# Co-segmentation accuracy per category beside the paper's Table 1, ablations (bench/ACCURACY.md).
add_executable(cosk_results results_table.cpp)
target_link_libraries(cosk_results PRIVATE cosk::cosk cosk_warnings)
set_target_properties(cosk_results PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
