# cosk::graph — the oneTBB flow graph that wires cosk::core's steps. No geometry here.

set(COSK_GRAPH_SOURCES
)

if(COSK_GRAPH_SOURCES)
  add_library(cosk_graph ${COSK_GRAPH_SOURCES})
  target_link_libraries(cosk_graph PUBLIC cosk::core TBB::tbb PRIVATE $<BUILD_INTERFACE:cosk_warnings>)
else()
  add_library(cosk_graph INTERFACE)
  target_link_libraries(cosk_graph INTERFACE cosk::core TBB::tbb)
endif()
add_library(cosk::graph ALIAS cosk_graph)
set_target_properties(cosk_graph PROPERTIES EXPORT_NAME graph)
target_include_directories(cosk_graph ${COSK_GRAPH_SCOPE}
  INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
