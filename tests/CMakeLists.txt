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
  target_compile_definitions(${name} PRIVATE COSK_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Each test carries its executable's name as a label, so CI can pick suites: ctest -L test_io
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 LABELS ${name})
endfunction()

cosk_add_test(test_mesh
  mesh/measures_test.cpp
  mesh/topology_test.cpp
  mesh/laplacian_test.cpp
  mesh/validate_mesh_test.cpp
  mesh/mesh_info_test.cpp
)

# io
cosk_add_test(test_io_write
  io/write_mesh_test.cpp
  io/segmentation_io_test.cpp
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
cosk_add_test(test_skeleton_io
  io/skeleton_io_test.cpp
)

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
  skeleton/skeleton_topology_test.cpp
  skeleton/resample_skeleton_test.cpp
  skeleton/feature_transform_test.cpp
  skeleton/keep_nodes_inside_test.cpp
  skeleton/extract_skeleton_contraction_test.cpp
  mesh/points_inside_mesh_test.cpp
  mesh/points_inside_closed_mesh_test.cpp
)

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
cosk_add_test(test_family
  family/compute_affinities_test.cpp
  family/aasc_test.cpp
  family/kmeans_test.cpp
  family/cluster_family_test.cpp
  family/refine_clusters_test.cpp
)

# prune
cosk_add_test(test_prune
  prune/prune_semantic_test.cpp
  prune/prune_skeleton_test.cpp
  prune/family_chain_test.cpp
)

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
if(TARGET cosk_cli)
  add_test(NAME Synth.CommandLine
    COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-synth
            -P ${CMAKE_CURRENT_SOURCE_DIR}/synth/cli_synth_test.cmake)
endif()

# graph
cosk_add_test(test_graph
  graph/run_family_pipeline_test.cpp
)

# pipeline
if(TARGET cosk_cli)
  add_test(NAME CliRun.RunsTheFamilyAndBlends
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli> -DDIR=${PROJECT_BINARY_DIR}/scratch/cli_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_check.cmake)
  set_tests_properties(CliRun.RunsTheFamilyAndBlends PROPERTIES TIMEOUT 900)
endif()
# MPI: 2 and 3 ranks (oversubscribed on this 2-core machine) give the single-process files.
find_program(COSK_MPIEXEC NAMES mpirun mpiexec)
if(TARGET cosk_cli AND COSK_HAVE_MPI AND COSK_MPIEXEC)
  add_test(NAME Mpi.RanksGiveTheSingleProcessFiles
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli> -DMPIEXEC=${COSK_MPIEXEC}
                   -DDIR=${PROJECT_BINARY_DIR}/scratch/mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_check.cmake)
  set_tests_properties(Mpi.RanksGiveTheSingleProcessFiles PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
cosk_add_test(test_pipeline
  pipeline/run_family_test.cpp
)
cosk_add_test(test_shape_cache
  pipeline/shape_cache_test.cpp
)

# robustness: `cosk run` like a user, on bad family members, limits, and determinism
if(TARGET cosk_cli)
  add_test(NAME CliRun.BadMembersAreReportedAndLeaveTheGoodOnesUnchanged
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli> -DBAD_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/bad
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_run_bad
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robust/cli_run_bad_members.cmake)
  add_test(NAME CliRun.LimitsRejectWithOneLineAndExitThree
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_run_limits
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robust/cli_run_limits.cmake)
  add_test(NAME CliRun.SameSeedSameBytesAtAnyThreadCount
           COMMAND ${CMAKE_COMMAND} -DCOSK=$<TARGET_FILE:cosk_cli>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_determinism
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robust/cli_determinism.cmake)
  set_tests_properties(CliRun.BadMembersAreReportedAndLeaveTheGoodOnesUnchanged
                       CliRun.LimitsRejectWithOneLineAndExitThree
                       CliRun.SameSeedSameBytesAtAnyThreadCount
                       PROPERTIES TIMEOUT 900 LABELS cli_run)
  set_tests_properties(CliRun.BadMembersAreReportedAndLeaveTheGoodOnesUnchanged PROPERTIES LABELS "cli_run;cli_run_bad")
  set_tests_properties(CliInfo.GoodFilesExitZero CliInfo.BadFilesExitThree PROPERTIES LABELS cli_info)
endif()

# report
cosk_add_test(test_report
  report/render_mesh_test.cpp
  report/write_image_test.cpp
  report/embedding_2d_test.cpp
  report/write_report_test.cpp
  report/skeleton_graph_io_test.cpp
)
find_package(PNG REQUIRED)
target_link_libraries(test_report PRIVATE PNG::PNG)
if(TARGET cosk_cli)
  # The report of a small synthetic family run, opened offline in headless Chromium.
  add_test(NAME Report.ChromiumScreenshotIsNotBlank
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/chromium_report_test.sh $<TARGET_FILE:cosk_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch/chromium_report)
  set_tests_properties(Report.ChromiumScreenshotIsNotBlank PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME Report.RenderCommandLine
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/cli_render_test.sh $<TARGET_FILE:cosk_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_render)
  set_tests_properties(Report.RenderCommandLine PROPERTIES TIMEOUT 300)
endif()
# accuracy of the whole pipeline on labelled families
cosk_add_test(test_accuracy
  accuracy/family_accuracy_test.cpp
)

# install: a consumer project configured against an install prefix
# Needs every installed target built (run it after a full build, as ctest normally is).
add_test(NAME Install.FindPackageConsumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=$<CONFIG>
    -DSANITIZE=${COSK_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(Install.FindPackageConsumer PROPERTIES TIMEOUT 900)
