# Test suites: one executable per tests/<suite>/<module>/ folder, linked
# against that module only, so each module's tests build on their own.
# CTest labels: unit, verification, cli, `examples` (every bundled example at
# its own settings: the Release run only, `make sanitize` leaves it out), and
# `slow` for long studies and `regress` for the regression studies of
# studies/regression but the fast one (docs/regression.md), which the default
# test command (`ctest -LE 'slow|regress'`) leaves out, and `root` for tests
# that need root (they skip themselves otherwise, e.g. mounting a small tmpfs
# to fill a disk), and `browser` for the report rendered by headless Chromium
# (`make test-browser`, which installs it; the default test command leaves
# it out).
include(GoogleTest)

function(bladesail_test_suite suite module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ${suite}_${module}_tests)
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET bladesail_${module})
    target_link_libraries(${target} PRIVATE bladesail_${module})
  else()
    target_link_libraries(${target} PRIVATE bladesail_cli)
  endif()
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE BLADESAIL_SOURCE_DIR="${BLADESAIL_SOURCE_DIR}")
  gtest_discover_tests(${target} PROPERTIES LABELS ${suite} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(suite unit verification slow examples root browser)
  file(GLOB modules RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${suite}
       ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*)
  foreach(module ${modules})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/${module})
      bladesail_test_suite(${suite} ${module})
    endif()
  endforeach()
endforeach()

# The browser suite (label `browser`, `make test-browser`) reads Chromium's
# PNG screenshots back with zlib.
if(TARGET browser_cli_tests)
  find_package(ZLIB REQUIRED)
  target_link_libraries(browser_cli_tests PRIVATE ZLIB::ZLIB)
endif()

# The command-line suite also drives the real program (signals to a child).
if(TARGET unit_cli_tests)
  add_dependencies(unit_cli_tests bladesail_exe)
  target_compile_definitions(unit_cli_tests PRIVATE BLADESAIL_EXE="$<TARGET_FILE:bladesail_exe>")
endif()

if(BLADESAIL_BUILD_BENCHMARKS)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(bench_sources)
    add_executable(bladesail_bench ${bench_sources})
    target_link_libraries(bladesail_bench PRIVATE bladesail_cli benchmark::benchmark
                          benchmark::benchmark_main)
    target_compile_definitions(bladesail_bench PRIVATE BLADESAIL_SOURCE_DIR="${BLADESAIL_SOURCE_DIR}")
  endif()
endif()

# The real program, driven as a user would: exit codes and messages.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.help COMMAND bladesail_exe --help)
add_test(NAME cli.validate_bundled_data
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bladesail_exe> -DROOT=${BLADESAIL_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_all.cmake)
function(bladesail_cli_exit name rc)
  string(REPLACE ";" "|" args "${ARGN}")  # expect_exit.cmake splits on |
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bladesail_exe> "-DARGS=${args}"
                   -DEXPECT_RC=${rc} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()
bladesail_cli_exit(cli.validate_invalid_exits_2 2 validate ${bad}/bad_unknown_key.json)
bladesail_cli_exit(cli.run_rotor_file_as_case_exits_2 2 run ${bad}/bad_unknown_key.json --out
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_run_bad)
bladesail_cli_exit(cli.report_not_an_output_folder_exits_2 2 report ${bad})
bladesail_cli_exit(cli.study_missing_file_exits_2 2 study whatever.json --out ${CMAKE_CURRENT_BINARY_DIR}/cli_study_missing)
# Regression of optimal settings (docs/regression.md): `bladesail regress` must
# pass (exit 0) on the committed baselines. The fast one runs in every `make
# test`; the others carry the label `regress` (`make regress`).
set(regression_dir ${BLADESAIL_SOURCE_DIR}/studies/regression)
bladesail_cli_exit(cli.regress_flap_damper_fast 0 regress ${regression_dir}/flap_damper_fast.json)
# Label examples too: a bundled study at its own settings, the Release run
# only (about 5 s; some 45 s of CPU under ASan, where the unit tests already
# cover the command on tiny transients).
set_tests_properties(cli.regress_flap_damper_fast PROPERTIES LABELS "cli;examples")
file(GLOB regressions CONFIGURE_DEPENDS ${regression_dir}/*.json)
foreach(file ${regressions})
  get_filename_component(name ${file} NAME_WE)
  if(NOT name STREQUAL "flap_damper_fast")
    add_test(NAME regress.${name} COMMAND bladesail_exe regress ${file} --threads 2)
    set_tests_properties(regress.${name} PROPERTIES LABELS regress PROCESSORS 2)
  endif()
endforeach()
add_test(NAME cli.modal_h46_json
         COMMAND bladesail_exe modal ${BLADESAIL_SOURCE_DIR}/data/rotors/h46.json --speeds-pct 0,100
                 --json)
set_tests_properties(cli.modal_h46_json PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "\"frequency_per_rev\"")
add_test(NAME cli.validate_unknown_key_message
         COMMAND bladesail_exe validate ${bad}/bad_unknown_key.json)
set_tests_properties(cli.validate_unknown_key_message PROPERTIES
  PASS_REGULAR_EXPRESSION "/hub/radious_m: unknown key \"radious_m\"; did you mean \"radius_m\"\\?")
set_tests_properties(cli.help cli.validate_bundled_data cli.validate_unknown_key_message
                     PROPERTIES LABELS cli)
