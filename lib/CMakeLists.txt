# cosk::core — the pure algorithm steps. Sources are listed explicitly, one block per stage.

set(COSK_CORE_SOURCES
  # mesh/
  src/mesh/measures.cpp
  src/mesh/topology.cpp
  src/mesh/laplacian.cpp
  src/mesh/validate_mesh.cpp
  src/mesh/mesh_info.cpp
  src/mesh/detail/surface.cpp
  src/mesh/points_inside_mesh.cpp
  src/mesh/points_inside_closed_mesh.cpp
  src/mesh/input_face_map.cpp

  # io/
  src/io/write_mesh.cpp
  src/io/segmentation_io.cpp
  src/io/skeleton_io.cpp
  src/io/labels_io.cpp
  src/io/read_mesh.cpp
  src/io/detail/mesh_reader.cpp
  src/io/detail/read_off.cpp
  src/io/detail/read_obj.cpp
  src/io/detail/read_ply.cpp
  src/io/detail/read_stl.cpp
  src/io/write_run_outputs.cpp
  src/io/write_image.cpp

  # skeleton/
  src/skeleton/extract_skeleton_mcf.cpp
  src/skeleton/skeletonizer.cpp
  src/skeleton/collapse_to_graph.cpp
  src/skeleton/skeleton_topology.cpp
  src/skeleton/resample_skeleton.cpp
  src/skeleton/feature_transform.cpp
  src/skeleton/extract_skeleton_contraction.cpp
  src/skeleton/detail/move_nodes_inside.cpp
  src/skeleton/keep_nodes_inside.cpp

  # descriptors/ (geodesics: heat method, AGD, GB, shape context)
  src/descriptors/heat_geodesics.cpp
  src/descriptors/detail/geodesic_sampling.cpp
  src/descriptors/compute_agd.cpp
  src/descriptors/compute_geodesic_to_base.cpp
  src/descriptors/compute_shape_context.cpp
  src/descriptors/compute_geodesic_descriptors.cpp
  # descriptors/ (SDF, conformal factor, normalisation, histograms, EMD)
  src/descriptors/compute_sdf.cpp
  src/descriptors/compute_conformal_factor.cpp
  src/descriptors/normalize_descriptor.cpp
  src/descriptors/edge_histograms.cpp
  src/descriptors/emd.cpp
  src/descriptors/compute_face_descriptors.cpp

  # family/
  src/family/compute_affinities.cpp
  src/family/aasc.cpp
  src/family/kmeans.cpp
  src/family/cluster_family.cpp
  src/family/refine_clusters.cpp

  # prune/
  src/prune/prune_semantic.cpp
  src/prune/prune_skeleton.cpp

  # segment/
  src/segment/alpha_expansion.cpp
  src/segment/match_labels.cpp
  src/segment/evaluate_segmentation.cpp
  src/segment/benchmark_metrics.cpp
  src/segment/cosegment.cpp

  # blend/
  src/blend/blend_shapes.cpp

  # synth/
  src/synth/polygonize.cpp
  src/synth/shapes.cpp
  src/synth/synth_family.cpp
  src/synth/detail/part_model.cpp

  # report/
  src/report/palette.cpp
  src/report/render_mesh.cpp
  src/report/embedding_2d.cpp
  src/report/render_shape_images.cpp
  src/report/write_report.cpp

  # pipeline/
  src/pipeline/pipeline_steps.cpp
  src/pipeline/run_family_sequential.cpp
  src/pipeline/shape_cache.cpp
  src/pipeline/shape_failure.cpp
)

add_library(cosk_core ${COSK_CORE_SOURCES})
add_library(cosk::core ALIAS cosk_core)
set_target_properties(cosk_core PROPERTIES EXPORT_NAME core OUTPUT_NAME cosk_core
                                           POSITION_INDEPENDENT_CODE ON)
target_include_directories(cosk_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(cosk_core PUBLIC cxx_std_20)
target_link_libraries(cosk_core
  PUBLIC Eigen3::Eigen TBB::tbb
  PRIVATE $<BUILD_INTERFACE:cosk_warnings> range-v3::range-v3 Spectra::Spectra OpenMeshCore
          embree nanoflann::nanoflann nlohmann_json::nlohmann_json PkgConfig::MAXFLOW PNG::PNG)
