cmake_minimum_required(VERSION 3.22)
# Same inputs and seed -> byte-identical outputs, across two runs and across --threads 1 and 2, for
# `cosk synth`, `cosk skeleton`, `cosk descriptors` and `cosk run` (every file of the run folder;
# family.json without its `timings`).
# Usage: cmake -DCOSK=<cosk> -DWORK_DIR=<scratch> -P cli_determinism.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
set(failures 0)
file(REMOVE_RECURSE "${WORK_DIR}")

function(cosk_must prefix)
  cosk_exec(${prefix} ${ARGN})
  if(NOT ${prefix}_rc EQUAL 0)
    message(FATAL_ERROR "cosk ${ARGN}: exit ${${prefix}_rc}: ${${prefix}_err}")
  endif()
endfunction()

foreach(t 1 2)
  cosk_must(s synth --family quadruped --count 2 --seed 9 --out "${WORK_DIR}/synth_t${t}" --threads ${t})
endforeach()
cosk_compare_trees("${WORK_DIR}/synth_t1" "${WORK_DIR}/synth_t2" "synth --threads 1 vs 2")
set(mesh "${WORK_DIR}/synth_t1/quadruped_00.off")

foreach(t 1 2)
  file(MAKE_DIRECTORY "${WORK_DIR}/skel_t${t}" "${WORK_DIR}/desc_t${t}")
  cosk_must(s skeleton "${mesh}" --out "${WORK_DIR}/skel_t${t}/skeleton.ply"
            --json "${WORK_DIR}/skel_t${t}/skeleton.json" --threads ${t})
  cosk_must(s descriptors "${mesh}" --out "${WORK_DIR}/desc_t${t}/faces.csv" --threads ${t})
endforeach()
cosk_compare_trees("${WORK_DIR}/skel_t1" "${WORK_DIR}/skel_t2" "skeleton --threads 1 vs 2")
cosk_compare_trees("${WORK_DIR}/desc_t1" "${WORK_DIR}/desc_t2" "descriptors --threads 1 vs 2")

foreach(run a:2 b:2 c:1)
  string(REPLACE ":" ";" run "${run}")
  list(GET run 0 tag)
  list(GET run 1 t)
  cosk_must(s run "${WORK_DIR}/synth_t1" --parts 4 --seed 5 --out "${WORK_DIR}/run_${tag}" --threads ${t})
endforeach()
cosk_compare_trees("${WORK_DIR}/run_a" "${WORK_DIR}/run_b" "run, two runs at --threads 2")
cosk_compare_trees("${WORK_DIR}/run_a" "${WORK_DIR}/run_c" "run --threads 2 vs 1")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} checks failed")
endif()
