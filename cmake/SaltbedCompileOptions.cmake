# Compile options shared by every saltbed target, collected in one interface
# target so that each module links it instead of repeating flags.

add_library(saltbed_compile_options INTERFACE)
add_library(saltbed::compile_options ALIAS saltbed_compile_options)

target_compile_options(saltbed_compile_options INTERFACE
  # No fused multiply-add contraction: the same seed must give the same bits
  # at every optimisation level and on every machine of this kind.
  -ffp-contract=off
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(SALTBED_WARNINGS_AS_ERRORS)
  target_compile_options(saltbed_compile_options INTERFACE -Werror)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer, the CI's second build
# (docs/reliability.md). GCC's -fsanitize=undefined leaves out
# float-cast-overflow (a double outside an integer's range converted to it),
# so it is named. Every finding is fatal (-fno-sanitize-recover=all): UBSan
# would otherwise print and go on, and the test would pass. -O1 -g whatever
# the build type (they come after the build type's flags, so they win): the
# level AddressSanitizer's documentation advises, with frame pointers and
# line numbers for the reports' stacks.
if(SALTBED_SANITIZE)
  set(saltbed_sanitizers -fsanitize=address,undefined,float-cast-overflow)
  target_compile_options(saltbed_compile_options INTERFACE
    ${saltbed_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)
  target_link_options(saltbed_compile_options INTERFACE ${saltbed_sanitizers})
endif()

# The fuzz build (fuzz/): every target instrumented for libFuzzer's coverage
# and checked by ASan and UBSan, with assertions on (-UNDEBUG after the
# build type's -DNDEBUG): saltbed's own and toml++'s, whose parser the fuzz
# build compiles from its headers (core/CMakeLists.txt).
if(SALTBED_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SALTBED_BUILD_FUZZERS needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++-14.")
  endif()
  target_compile_options(saltbed_compile_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -UNDEBUG)
  target_link_options(saltbed_compile_options INTERFACE -fsanitize=address,undefined)
endif()
