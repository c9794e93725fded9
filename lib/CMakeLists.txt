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

  # io/
  src/io/skeleton_io.cpp
  src/io/read_mesh.cpp
  src/io/detail/mesh_reader.cpp
  src/io/detail/read_off.cpp
  src/io/detail/read_obj.cpp
  src/io/detail/read_ply.cpp
  src/io/detail/read_stl.cpp

  # skeleton/
  src/skeleton/extract_skeleton_mcf.cpp
  src/skeleton/skeletonizer.cpp
  src/skeleton/collapse_to_graph.cpp
  src/skeleton/skeleton_topology.cpp
  src/skeleton/resample_skeleton.cpp
  src/skeleton/feature_transform.cpp
  src/skeleton/extract_skeleton_contraction.cpp

  # descriptors/

  # family/

  # prune/

  # segment/

  # blend/

  # synth/
  src/synth/polygonize.cpp
  src/synth/shapes.cpp

  # report/

  # pipeline/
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
          embree nanoflann::nanoflann nlohmann_json::nlohmann_json PkgConfig::MAXFLOW)
