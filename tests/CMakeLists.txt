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
  mesh/validate_mesh_test.cpp
  mesh/mesh_info_test.cpp
)

# io
cosk_add_test(test_skeleton_io
  io/skeleton_io_test.cpp
)
cosk_add_test(test_io
  io/read_mesh_test.cpp
  io/bad_corpus_test.cpp
)
target_compile_definitions(test_io PRIVATE COSK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(TARGET cosk_cli)
  # The command line on the corpus: exit 0 and a quiet stderr on good files; exit 3 and exactly
  # one stderr line naming the file on every bad one.
  add_test(NAME CliInfo.GoodFilesExitZero
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/data/good
                   -DEXPECT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/io/cli_info_check.cmake)
  add_test(NAME CliInfo.BadFilesExitThree
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/data/bad
                   -DEXPECT=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/io/cli_info_check.cmake)
  set_tests_properties(CliInfo.GoodFilesExitZero CliInfo.BadFilesExitThree PROPERTIES TIMEOUT 120)
endif()

# skeleton
cosk_add_test(test_skeleton_mcf
  skeleton/extract_skeleton_mcf_test.cpp
)
if(TARGET cosk_cli)
  add_test(NAME CliSkeleton.WritesPlyCorrJson
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
                   -DMESH=${CMAKE_CURRENT_SOURCE_DIR}/data/good/cube_quads.obj
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_skeleton_good -DEXPECT=0
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/skeleton/cli_skeleton_check.cmake)
  add_test(NAME CliSkeleton.OpenMeshExitsThree
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
                   -DMESH=${CMAKE_CURRENT_SOURCE_DIR}/data/bad/open_box.off
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_skeleton_bad -DEXPECT=3
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/skeleton/cli_skeleton_check.cmake)
  set_tests_properties(CliSkeleton.WritesPlyCorrJson CliSkeleton.OpenMeshExitsThree PROPERTIES TIMEOUT 120)
endif()
cosk_add_test(test_skeleton
  skeleton/collapse_to_graph_test.cpp
  skeleton/resample_skeleton_test.cpp
  skeleton/feature_transform_test.cpp
  skeleton/extract_skeleton_contraction_test.cpp
  mesh/points_inside_mesh_test.cpp
)

# descriptors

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
