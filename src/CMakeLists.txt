# One static library per module folder (a folder is a module with one job),
# linked with its declared dependencies; `bladesail` is all of them.
function(bladesail_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(bladesail_${name} STATIC ${sources})
    target_include_directories(bladesail_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(bladesail_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  else()
    add_library(bladesail_${name} INTERFACE)
    target_include_directories(bladesail_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(bladesail_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()

bladesail_module(core DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS bladesail_xxhash)
# The program version recorded in results (core/version.hpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/version.cpp PROPERTIES
  COMPILE_DEFINITIONS BLADESAIL_VERSION="${PROJECT_VERSION}")
bladesail_module(rotor DEPENDS bladesail_core)
bladesail_module(structure DEPENDS bladesail_rotor PRIVATE_DEPENDS bladesail_suitesparse)
bladesail_module(aero DEPENDS bladesail_core)
bladesail_module(environment DEPENDS bladesail_core)
bladesail_module(operation DEPENDS bladesail_core)
# Control design: the Riccati solvers use LAPACK's ordered real Schur form (dgees).
find_package(LAPACK REQUIRED)
bladesail_module(control DEPENDS bladesail_core PRIVATE_DEPENDS LAPACK::LAPACK)
bladesail_module(dynamics
  DEPENDS bladesail_structure bladesail_aero bladesail_environment bladesail_operation
  PRIVATE_DEPENDS bladesail_suitesparse OpenMP::OpenMP_CXX)
bladesail_module(analysis DEPENDS bladesail_dynamics bladesail_control
  PRIVATE_DEPENDS OpenMP::OpenMP_CXX)

# Plots (gnuplot scripts beside their data) and the HTML report of output folders.
bladesail_module(report DEPENDS bladesail_core)

add_library(bladesail INTERFACE)
target_link_libraries(bladesail INTERFACE bladesail_analysis)

# The command-line front end as a library, so tests can drive every command.
file(GLOB BLADESAIL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM BLADESAIL_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_main.cpp)
add_library(bladesail_cli STATIC ${BLADESAIL_CLI_SOURCES})
target_link_libraries(bladesail_cli PUBLIC bladesail bladesail_optim bladesail_report CLI11::CLI11)

add_executable(bladesail_exe cli/main.cpp)
set_target_properties(bladesail_exe PROPERTIES OUTPUT_NAME bladesail
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(bladesail_exe PRIVATE bladesail_cli)

# Regenerates the key tables of docs/file-formats.md (`make docs`).
add_executable(bladesail_docs cli/docs_main.cpp)
set_target_properties(bladesail_docs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(bladesail_docs PRIVATE bladesail_cli)
