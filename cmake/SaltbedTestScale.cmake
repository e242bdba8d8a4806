# The share of their full size at which the long tests run (tests/test_scale.hpp).
#
# saltbed_test_scale(<out> <value> <sanitize>) sets <out> to the scale the
# tests are compiled with: <value> when given, otherwise 1, or 0.1 when
# <sanitize> is true (the sanitizer build runs the engine 9 to 35 times
# slower, docs/reliability.md). A value must be a decimal in [0.1, 1]: the
# reduced tests were checked at a tenth (drift measured on 10^5 hops, a
# contact beyond 80 degrees among 2000 descents), and below it they grow
# too small for what they assert. Anything else stops the configuration
# with a message naming SALTBED_TEST_SCALE.

function(saltbed_test_scale out value sanitize)
  if(value STREQUAL "")
    if(sanitize)
      set(${out} 0.1 PARENT_SCOPE)
    else()
      set(${out} 1 PARENT_SCOPE)
    endif()
    return()
  endif()
  # A plain decimal first: if() would read "nan", "inf", "1e-3" or " 0.5"
  # as numbers or fail on them in ways that name nothing.
  if(NOT value MATCHES "^(0|1)?(\\.[0-9]+)?$" OR value STREQUAL "." OR
     value LESS 0.1 OR value GREATER 1)
    message(FATAL_ERROR "SALTBED_TEST_SCALE must be a decimal in [0.1, 1] (or empty for the "
                        "default: 1, or 0.1 with SALTBED_SANITIZE), got '${value}'")
  endif()
  set(${out} ${value} PARENT_SCOPE)
endfunction()
