find_package(CLI11 2 REQUIRED CONFIG)

# The cosk command-line program: one file per subcommand.
add_executable(cosk_cli
  cosk/main.cpp
  cosk/cmd_synth.cpp
  cosk/cmd_info.cpp
  cosk/cmd_skeleton.cpp
  cosk/cmd_descriptors.cpp
  cosk/cmd_eval.cpp
  cosk/cmd_run.cpp
  cosk/cmd_blend.cpp
  cosk/cmd_render.cpp
)
set_target_properties(cosk_cli PROPERTIES OUTPUT_NAME cosk RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(cosk_cli PRIVATE cosk::cosk CLI11::CLI11 nlohmann_json::nlohmann_json cosk_warnings)
install(TARGETS cosk_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Numbered examples: each is runnable and registered as a test so it cannot rot.
add_executable(example_01_custom_pipeline 01_custom_pipeline.cpp)
target_link_libraries(example_01_custom_pipeline PRIVATE cosk::cosk cosk_warnings)
if(COSK_BUILD_TESTS)
  add_test(NAME Example.01_CustomPipeline
           COMMAND example_01_custom_pipeline ${CMAKE_BINARY_DIR}/scratch/example_01)
  set_tests_properties(Example.01_CustomPipeline PROPERTIES
    PASS_REGULAR_EXPRESSION "4 shapes done, 0 failed" TIMEOUT 600)
endif()
