# cosk::graph — the oneTBB flow graph that wires cosk::core's steps. No geometry here.

add_library(cosk_graph
  src/run_family_pipeline.cpp
  src/trace.cpp
  src/run_family_mpi.cpp
)
add_library(cosk::graph ALIAS cosk_graph)
set_target_properties(cosk_graph PROPERTIES EXPORT_NAME graph OUTPUT_NAME cosk_graph
                                            POSITION_INDEPENDENT_CODE ON)
target_include_directories(cosk_graph
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cosk_graph PUBLIC cosk::core TBB::tbb
                                 PRIVATE $<BUILD_INTERFACE:cosk_warnings> nlohmann_json::nlohmann_json)

# Optional: the family pipeline over MPI (cosk run --mpi), when MPI is installed.
option(COSK_WITH_MPI "Build the MPI family pipeline when MPI is found" ON)
if(COSK_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(cosk_graph PRIVATE MPI::MPI_CXX)
  target_compile_definitions(cosk_graph PRIVATE COSK_HAVE_MPI)
  message(STATUS "cosk: MPI found, building the MPI family pipeline")
endif()
set(COSK_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
