cmake_minimum_required(VERSION 3.22)
project(cosk VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Co-skeletons: consistent curve skeletons for shape families")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, examples and benchmarks are on by default only when cosk is the top-level project.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" COSK_TOP_LEVEL)
option(COSK_BUILD_TESTS "Build the GoogleTest suite" ${COSK_TOP_LEVEL})
option(COSK_BUILD_EXAMPLES "Build the cosk program and numbered examples" ${COSK_TOP_LEVEL})
option(COSK_BUILD_BENCH "Build the Google Benchmark programs" ${COSK_TOP_LEVEL})
option(COSK_SANITIZE "Build with sanitizers: address (ASan+UBSan) or thread" "")
option(COSK_FUZZ "Build the libFuzzer targets of the mesh readers (clang only; tests/fuzz)" OFF)

include(GNUInstallDirs)

# --- dependencies: all from Debian packages, never downloaded -------------------------------
find_package(TBB 2021 REQUIRED CONFIG)
find_package(range-v3 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(spectra REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG)
find_package(embree 3 REQUIRED CONFIG)
find_package(nanoflann REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)

# Warnings live in an interface target so consumers never inherit them.
add_library(cosk_warnings INTERFACE)
target_compile_options(cosk_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion
     -Wno-unused-parameter -Wno-maybe-uninitialized>)

if(COSK_SANITIZE STREQUAL "address")
  # vptr is off: TBB's flow-graph tasks are allocated inside the uninstrumented libtbb and
  # downcast in its headers, which UBSan's vptr check reports as a bad downcast (false positive).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(COSK_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

add_subdirectory(lib)
add_subdirectory(graph)

add_library(cosk_all INTERFACE)
add_library(cosk::cosk ALIAS cosk_all)
set_target_properties(cosk_all PROPERTIES EXPORT_NAME cosk)
target_link_libraries(cosk_all INTERFACE cosk::core cosk::graph)

if(COSK_BUILD_TESTS)
  enable_testing()
endif()
if(COSK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(COSK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(COSK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(COSK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# --- install + CMake package so downstream find_package(cosk) works -------------------------
include(CMakePackageConfigHelpers)
install(TARGETS cosk_core cosk_graph cosk_all EXPORT coskTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY lib/include/cosk graph/include/cosk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN detail EXCLUDE)
install(EXPORT coskTargets NAMESPACE cosk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cosk)
configure_package_config_file(cmake/coskConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/coskConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cosk)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/coskConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/coskConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/coskConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cosk)
