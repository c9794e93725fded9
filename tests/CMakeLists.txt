find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Shared test support: locating ../shared/data, unpacking Princeton categories, fixtures.
add_library(cosk_test_support STATIC support/test_data.cpp)
target_include_directories(cosk_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosk_test_support PUBLIC cosk::cosk GTest::gtest)
target_compile_definitions(cosk_test_support PRIVATE
  COSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COSK_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test executable per stage, so a stage builds and runs alone:
#   cmake --build build --target test_mesh && ctest --test-dir build -R Mesh
function(cosk_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cosk_test_support cosk::cosk GTest::gtest_main cosk_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

cosk_add_test(test_mesh
  mesh/measures_test.cpp
  mesh/topology_test.cpp
  mesh/laplacian_test.cpp
)

# io
cosk_add_test(test_io_write
  io/write_mesh_test.cpp
  io/segmentation_io_test.cpp
)

# skeleton

# descriptors

# family

# prune

# segment
cosk_add_test(test_segment
  segment/alpha_expansion_test.cpp
  segment/evaluate_segmentation_test.cpp
  segment/benchmark_metrics_test.cpp
  segment/cosegment_test.cpp
  io/labels_io_test.cpp
)
add_test(NAME SegmentCli.EvalScoresAConsistentRenamingAsOne
         COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/eval_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/segment/eval_cli_test.cmake)
set_tests_properties(SegmentCli.EvalScoresAConsistentRenamingAsOne PROPERTIES TIMEOUT 300)

# blend
cosk_add_test(test_blend
  blend/blend_shapes_test.cpp
)

# synth
cosk_add_test(test_synth
  synth/polygonize_test.cpp
  synth/synth_family_test.cpp
)

# graph

# pipeline

# install: a consumer project configured against an install prefix
