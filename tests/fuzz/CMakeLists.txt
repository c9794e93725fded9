# libFuzzer targets, one per mesh reader: fuzz_read_off, fuzz_read_obj, fuzz_read_ply,
# fuzz_read_stl. Configure a separate build dir with clang and -DCOSK_FUZZ=ON, e.g.
#   CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOSK_FUZZ=ON
#   cmake --build build-fuzz -j1 --target cosk_fuzzers
# and run them with tests/fuzz/run_fuzzers.sh. The readers and validate_mesh are compiled here
# again with fuzzer coverage + ASan + UBSan; nothing else of cosk is needed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "COSK_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(cosk_fuzz_sources
  ${PROJECT_SOURCE_DIR}/lib/src/io/detail/mesh_reader.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/detail/read_off.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/detail/read_obj.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/detail/read_ply.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/detail/read_stl.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/mesh/validate_mesh.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/mesh/topology.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/mesh/measures.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/mesh/detail/surface.cpp)

set(cosk_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
add_library(cosk_fuzz_io STATIC ${cosk_fuzz_sources})
target_include_directories(cosk_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/lib/include ${PROJECT_SOURCE_DIR}/lib/src)
target_link_libraries(cosk_fuzz_io PUBLIC Eigen3::Eigen)
target_compile_options(cosk_fuzz_io PRIVATE ${cosk_fuzz_flags})

add_custom_target(cosk_fuzzers)
foreach(format off obj ply stl)
  add_executable(fuzz_read_${format} fuzz_read_mesh.cpp)
  target_compile_definitions(fuzz_read_${format} PRIVATE COSK_FUZZ_FORMAT=${format})
  target_compile_options(fuzz_read_${format} PRIVATE ${cosk_fuzz_flags})
  target_link_options(fuzz_read_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_read_${format} PRIVATE cosk_fuzz_io)
  add_dependencies(cosk_fuzzers fuzz_read_${format})
endforeach()
