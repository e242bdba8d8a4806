# End-to-end test of `saltbed compare`: one run per bed model on the same
# seeds, compare.csv / compare.md / compare.png, and its errors. Run by
# ctest as
#   cmake -DSALTBED=<program> -DWORK_DIR=<dir> -DSCENES=<assets/scenes> -P compare_cli_test.cmake

cmake_minimum_required(VERSION 3.25)  # modern policies: quoted if() arguments are strings

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failures 0)

include(${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake)
macro(run_saltbed expected name)
  run(${expected} ${name} "${SALTBED}" ${ARGN})
endmacro()
function(fail message)
  message(SEND_ERROR "${message}")
  math(EXPR failures "${failures} + 1")
  set(failures ${failures} PARENT_SCOPE)
endfunction()

set(scene "${SCENES}/default.toml")
set(models kharlamov sekine_kikkawa nino_garcia loukertchenko lee_hsu)

run_saltbed(0 "compare" compare "${scene}" --trajectories 4 --hops 10 --out cmp)
expect_match("compare prints the table" "\\| kharlamov \\| Kharlamov \\(the paper\\) \\|" "${OUT}")

# compare.csv: a header and one row per model, in all_bed_models() order.
file(STRINGS "${WORK_DIR}/cmp/compare.csv" rows)
list(LENGTH rows row_count)
expect_equal("compare.csv lines" "${row_count}" "6")
list(GET rows 0 header)
expect_match("compare.csv header" "^model,citation,hops,length_mean,length_se,length_sd,apex_mean,"
             "${header}")
set(k 1)
foreach(model ${models})
  if(k LESS row_count)
    list(GET rows ${k} row)
    expect_match("compare.csv row ${k}" "^${model}," "${row}")
  endif()
  foreach(file hops.csv collisions.csv summary.json)
    if(NOT EXISTS "${WORK_DIR}/cmp/${model}/${file}")
      fail("compare: ${model}/${file} was not written")
    endif()
  endforeach()
  math(EXPR k "${k} + 1")
endforeach()
foreach(file compare.md compare.png)
  if(NOT EXISTS "${WORK_DIR}/cmp/${file}")
    fail("compare: ${file} was not written")
  endif()
endforeach()
file(READ "${WORK_DIR}/cmp/compare.md" markdown)
set(in_order "")
foreach(model ${models})
  string(APPEND in_order "\\| ${model} \\|.*")
endforeach()
expect_match("compare.md names every model in order" "${in_order}" "${markdown}")
# Lee & Hsu has no impact angle and no stick share.
expect_match("compare.md lee_hsu has no angle" "\\| lee_hsu \\|[^\n]*\\| — \\| — \\|"
             "${markdown}")

# The paper's model in compare is exactly `saltbed run` with the same
# options: same seeds, same rows, the same mean hop length.
run_saltbed(0 "run kharlamov" run "${scene}" --trajectories 4 --hops 10 --out run)
file(READ "${WORK_DIR}/run/summary.json" summary)
string(JSON run_length GET "${summary}" statistics hops length mean_scaled)
if(row_count GREATER 1)
  list(GET rows 1 kharlamov_row)
  string(REPLACE "," ";" kharlamov_fields "${kharlamov_row}")
  list(GET kharlamov_fields 3 compare_length)
  expect_same_number("kharlamov mean hop length" "${compare_length}" "${run_length}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/run/hops.csv"
                        "${WORK_DIR}/cmp/kharlamov/hops.csv" RESULT_VARIABLE differ)
if(differ)
  fail("compare's kharlamov/hops.csv differs from saltbed run's")
endif()

# Errors: status 2 and one line naming the problem.
run_saltbed(2 "compare missing scene" compare "${WORK_DIR}/no_such_scene.toml" --out bad)
expect_match("missing scene message" "^saltbed: [^\n]*no_such_scene.toml[^\n]*\n$" "${ERR}")
run_saltbed(2 "compare no scene" compare)
expect_match("no scene message" "^saltbed: [^\n]*scene[^\n]*\n$" "${ERR}")
run_saltbed(2 "compare bad trajectories" compare "${scene}" --trajectories many --out bad)
expect_match("bad trajectories message" "^saltbed: [^\n]*trajectories[^\n]*\n$" "${ERR}")
run_saltbed(2 "compare unknown option" compare "${scene}" --model nino_garcia --out bad)
expect_match("unknown option message" "^saltbed: [^\n]*--model[^\n]*\n$" "${ERR}")
run_saltbed(2 "compare bad set" compare "${scene}" --set bed.sigma_r=0.5 --out bad)
expect_match("bad set message" "^saltbed: [^\n]*bed.sigma_r[^\n]*\n$" "${ERR}")
run_saltbed(2 "compare a bed study" compare "${SCENES}/bed_only.toml" --out bad)
expect_match("bed study message" "^saltbed: [^\n]*saltation[^\n]*\n$" "${ERR}")
if(EXISTS "${WORK_DIR}/bad")
  fail("a compare that failed on its input wrote ${WORK_DIR}/bad")
endif()
run_saltbed(0 "compare help" compare --help)
expect_match("compare help" "--trajectories" "${OUT}")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} compare check(s) failed")
endif()
