cmake_minimum_required(VERSION 3.25)
# Run after each link of conformance_runner (cmake -P): turns `conformance_runner --list` into
# SCENE_LIST (one name a line, for the report) and OUTPUT (one CTest test per scene, for ctest).
# Inputs: RUNNER, VERDICT, VERDICTS, SCENE_LIST, OUTPUT.
execute_process(COMMAND ${RUNNER} --list OUTPUT_VARIABLE listing RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${RUNNER} --list failed: ${status}")
endif()
string(REPLACE "\n" ";" scenes "${listing}")
list(FILTER scenes EXCLUDE REGEX "^$")

set(tests "")
foreach(scene IN LISTS scenes)
  string(APPEND tests
    "add_test(conformance.${scene} \"${VERDICT}\" --verdicts \"${VERDICTS}\" --scene ${scene})\n"
    "set_tests_properties(conformance.${scene} PROPERTIES FIXTURES_REQUIRED conformance_verdicts"
    " LABELS conformance)\n")
endforeach()
file(WRITE ${SCENE_LIST} "${listing}")
file(WRITE ${OUTPUT} "${tests}")
