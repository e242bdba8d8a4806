# Checks shared by the command-line test scripts (cli_test.cmake,
# viewer_cli_test.cmake). Each counts a failure in `failures` and reports
# it with SEND_ERROR, so that one run lists every failed check.
#
# run(<expected exit status> <name> command...): runs the command in
# WORK_DIR (with a timeout of TIMEOUT_SECONDS when set), stores its
# stdout/stderr in OUT/ERR, and checks the exit status.
macro(run expected name)
  if(DEFINED TIMEOUT_SECONDS)
    set(timeout TIMEOUT ${TIMEOUT_SECONDS})
  else()
    set(timeout)
  endif()
  execute_process(COMMAND ${ARGN}
                  RESULT_VARIABLE status OUTPUT_VARIABLE OUT ERROR_VARIABLE ERR
                  WORKING_DIRECTORY "${WORK_DIR}" ${timeout})
  if(NOT status EQUAL ${expected})
    message(SEND_ERROR "${name}: exit status ${status}, expected ${expected}\n${OUT}\n${ERR}")
    math(EXPR failures "${failures} + 1")
  endif()
endmacro()

# A function, not a macro: macro arguments are pasted as text and their
# backslashes parsed again, which would break the regular expressions.
function(expect_match name regex text)
  if(NOT "${text}" MATCHES "${regex}")
    message(SEND_ERROR "${name}: output does not match '${regex}':\n${text}")
    math(EXPR failures "${failures} + 1")
    set(failures ${failures} PARENT_SCOPE)
  endif()
endfunction()

# Two texts of the same double ("11.94115315841919" from a CSV's shortest
# form and "11.941153158419191" from CMake's JSON, which prints 17 digits):
# if() compares them as numbers.
function(expect_same_number name actual expected)
  if(NOT ("${actual}" LESS "${expected}" OR "${actual}" GREATER "${expected}")
     AND "${actual}" MATCHES "^-?[0-9.]+([eE][-+]?[0-9]+)?$"
     AND "${expected}" MATCHES "^-?[0-9.]+([eE][-+]?[0-9]+)?$")
    return()
  endif()
  message(SEND_ERROR "${name}: got '${actual}', expected the number '${expected}'")
  math(EXPR failures "${failures} + 1")
  set(failures ${failures} PARENT_SCOPE)
endfunction()

function(expect_equal name actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(SEND_ERROR "${name}: got '${actual}', expected '${expected}'")
    math(EXPR failures "${failures} + 1")
    set(failures ${failures} PARENT_SCOPE)
  endif()
endfunction()
