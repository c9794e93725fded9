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

# skeleton

# descriptors
cosk_add_test(test_geodesics
  descriptors/heat_geodesics_test.cpp
  descriptors/compute_agd_test.cpp
  descriptors/compute_geodesic_to_base_test.cpp
  descriptors/compute_shape_context_test.cpp
)

cosk_add_test(test_descriptors
  descriptors/compute_sdf_test.cpp
  descriptors/compute_conformal_factor_test.cpp
  descriptors/normalize_descriptor_test.cpp
  descriptors/edge_histograms_test.cpp
  descriptors/emd_test.cpp
  descriptors/compute_face_descriptors_test.cpp
  descriptors/cmd_descriptors_test.cpp
)
if(TARGET cosk_cli)
  add_dependencies(test_descriptors cosk_cli)
  target_compile_definitions(test_descriptors PRIVATE COSK_CLI_PATH="$<TARGET_FILE:cosk_cli>")
endif()

# family

# prune

# segment

# blend

# synth
cosk_add_test(test_synth
  synth/polygonize_test.cpp
)

# graph

# pipeline

# install: a consumer project configured against an install prefix
