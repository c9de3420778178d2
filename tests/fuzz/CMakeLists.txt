# libFuzzer harnesses, one per reader (docs/validation/fuzzing.md). Built only
# with -DBLADESAIL_FUZZ=ON and clang; the whole tree is then compiled with
# coverage instrumentation and ASan + UBSan (top-level CMakeLists.txt); the
# same build runs the sanitizer tests (`make check-build`, Makefile).
# Run them with tests/fuzz/run_all.sh (CI, ~1 min each) or `make fuzz` (longer).
add_custom_target(fuzz_all)

function(bladesail_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE BLADESAIL_SOURCE_DIR="${BLADESAIL_SOURCE_DIR}"
                                             ${ARG_DEFINES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_all ${name})
endfunction()

bladesail_fuzzer(fuzz_csv_table fuzz_csv_table.cpp LIBS bladesail_core)
bladesail_fuzzer(fuzz_airfoil_csv fuzz_airfoil_csv.cpp LIBS bladesail_aero)
bladesail_fuzzer(fuzz_profile_csv fuzz_profile_csv.cpp LIBS bladesail_operation)
bladesail_fuzzer(fuzz_spectrum_csv fuzz_spectrum_csv.cpp LIBS bladesail_environment)
bladesail_fuzzer(fuzz_airwake_csv fuzz_airwake.cpp LIBS bladesail_environment
                 DEFINES FUZZ_AIRWAKE_CSV)
bladesail_fuzzer(fuzz_airwake_tecplot fuzz_airwake.cpp LIBS bladesail_environment)

# JSON documents of each kind, read as if they sat in the folder of the bundled
# files of that kind (so the seeds' relative paths resolve).
# The shared body is compiled once.
add_library(fuzz_json_document STATIC fuzz_json_document.cpp)
target_link_libraries(fuzz_json_document PUBLIC bladesail_cli)
target_include_directories(fuzz_json_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fuzz_json_document PRIVATE BLADESAIL_SOURCE_DIR="${BLADESAIL_SOURCE_DIR}")
foreach(spec "rotor;data/rotors" "airfoil;data/airfoils" "case;studies/examples"
             "shol;studies/examples" "section;studies/examples" "study;studies/examples"
             "regression;studies/regression")
  list(GET spec 0 kind)
  list(GET spec 1 base)
  bladesail_fuzzer(fuzz_json_${kind} fuzz_json_kind.cpp LIBS fuzz_json_document
                   DEFINES FUZZ_KIND="${kind}" FUZZ_BASE="${base}")
endforeach()

# The gnuplot/HTML quoting functions (issue #12, "no shell").
bladesail_fuzzer(fuzz_quoting fuzz_quoting.cpp LIBS bladesail_core)
