# cosk eval end to end on a synthetic family: the truth with its
# labels renamed consistently (accuracy 1), a missing truth (exit 3), a usage error (exit 2).
#   cmake -DCOSK=<cosk binary> -DDIR=<scratch folder> -P eval_cli_test.cmake
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}/pred")
execute_process(COMMAND "${COSK}" synth --family quadruped --count 2 --seed 3 --out "${DIR}/truth"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cosk synth failed: ${rc}")
endif()
file(GLOB segs "${DIR}/truth/*.seg")
list(LENGTH segs count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "expected 2 synthetic shapes, got ${count}")
endif()
# Predictions: the truth with every label shifted by 10 (a consistent renaming), run layout.
foreach(seg IN LISTS segs)
  get_filename_component(name "${seg}" NAME_WE)
  file(STRINGS "${seg}" labels)
  set(shifted "")
  foreach(l IN LISTS labels)
    math(EXPR s "${l} + 10")
    string(APPEND shifted "${s}\n")
  endforeach()
  file(WRITE "${DIR}/pred/${name}/labels.seg" "${shifted}")
endforeach()
execute_process(COMMAND "${COSK}" eval --pred "${DIR}/pred" --truth "${DIR}/truth"
                        --json "${DIR}/eval.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cosk eval failed: ${rc}")
endif()
if(NOT out MATCHES "family \\(mean\\) +1\\.000 +1\\.000")
  message(FATAL_ERROR "family accuracy of a consistent renaming is not 1")
endif()
file(READ "${DIR}/eval.json" json)
string(JSON acc GET "${json}" family accuracy)
if(acc LESS 0.999999)  # accumulated area weights: equal to 1 up to rounding
  message(FATAL_ERROR "JSON family accuracy ${acc} != 1")
endif()
# A prediction without truth: still scores the others, exits 3.
file(WRITE "${DIR}/pred/nobody.seg" "0\n0\n")
execute_process(COMMAND "${COSK}" eval --pred "${DIR}/pred" --truth "${DIR}/truth"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR NOT err MATCHES "nobody: no ground truth")
  message(FATAL_ERROR "missing truth: exit ${rc}, stderr: ${err}")
endif()
# Usage error: exit 2.
execute_process(COMMAND "${COSK}" eval --truth "${DIR}/truth" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "missing --pred: exit ${rc}, expected 2")
endif()
