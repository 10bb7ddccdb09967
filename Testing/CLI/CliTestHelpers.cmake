# Shared by the command-line tests: run_tool(NAME EXPECTED_RC EXPECTED_TEXT ARGS...) runs
# ${TOOL} in ${WORK_DIR} and checks its exit code, that the output contains the text, and
# that a failure is exactly one line on stderr with nothing on stdout.
function(run_tool name expected_rc expected_text)
  execute_process(COMMAND "${TOOL}" ${ARGN}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc STREQUAL "${expected_rc}")
    message(FATAL_ERROR "${name}: exit code ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif ()
  string(FIND "${out}${err}" "${expected_text}" found)
  if (found EQUAL -1)
    message(FATAL_ERROR "${name}: output lacks '${expected_text}'\n${out}\n${err}")
  endif ()
  if (NOT expected_rc EQUAL 0)
    string(STRIP "${err}" stripped)
    string(FIND "${stripped}" "\n" newline)
    if (NOT newline EQUAL -1 OR NOT out STREQUAL "")
      message(FATAL_ERROR "${name}: the error is not one line on stderr:\n${out}\n${err}")
    endif ()
  endif ()
  message(STATUS "${name}: ok")
endfunction()
