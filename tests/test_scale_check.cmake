# SALTBED_TEST_SCALE (cmake/SaltbedTestScale.cmake): every value outside
# [0.1, 1] or not a plain decimal stops the configuration with one line
# naming the variable; the accepted ones and the defaults give the scale.
#   cmake -DMODULE=<cmake/SaltbedTestScale.cmake> -P test_scale_check.cmake
# Each value is tried in a cmake of its own (a FATAL_ERROR ends the script
# that meets it): this script calls itself with VALUE set.

cmake_minimum_required(VERSION 3.25)
include(${MODULE})

if(DEFINED VALUE)
  saltbed_test_scale(scale "${VALUE}" "${SANITIZE}")
  message(STATUS "scale=${scale}")
  return()
endif()

set(failures 0)
# try(<value> <sanitize> <expected scale, or "refused">)
function(try value sanitize expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -DMODULE=${MODULE} "-DVALUE=${value}"
                          -DSANITIZE=${sanitize} -P ${CMAKE_CURRENT_LIST_FILE}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps a message's lines: compare it with its spaces collapsed.
  string(REGEX REPLACE "[ \n]+" " " err_flat "${err}")
  string(FIND "${err_flat}" "SALTBED_TEST_SCALE must be a decimal in [0.1, 1]" named)
  string(FIND "${err_flat}" "got '${value}'" quoted)
  if(expected STREQUAL "refused")
    if(status EQUAL 0 OR named EQUAL -1 OR quoted EQUAL -1)
      message(SEND_ERROR "'${value}' was not refused by name (status ${status}): ${out}${err}")
      math(EXPR failures "${failures} + 1")
    endif()
  elseif(NOT status EQUAL 0 OR NOT out MATCHES "scale=${expected}\n")
    message(SEND_ERROR "'${value}' (sanitize ${sanitize}): expected scale ${expected}, "
                       "got status ${status}: ${out}${err}")
    math(EXPR failures "${failures} + 1")
  endif()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

try("" OFF 1)
try("" ON 0.1)
try(0.1 OFF 0.1)
try(0.25 ON 0.25)
try(1 ON 1)
try(1.0 OFF 1.0)
foreach(bad -0.5 -1 0 0.0 0.09 0.01 1.01 2 10 1e300 1e-3 nan NaN inf -inf . abc 0.5x " 0.5"
            "0,5" 00.5 0x1)
  try("${bad}" OFF refused)
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} SALTBED_TEST_SCALE check(s) failed")
endif()
