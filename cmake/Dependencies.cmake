# Finds every third-party dependency. A missing one stops configure with the
# Debian package that provides it, so a newcomer knows exactly what to install.

function(bladesail_require found debian_package what)
  if(NOT ${found})
    message(FATAL_ERROR
      "bladesail needs ${what}. Install it with:\n"
      "  apt-get update && apt-get install -y ${debian_package}\n"
      "or run `make deps`, which installs every dependency.")
  endif()
endfunction()

find_package(Eigen3 3.4 QUIET NO_MODULE)
bladesail_require(Eigen3_FOUND libeigen3-dev "Eigen 3.4")

find_package(nlohmann_json 3 QUIET)
bladesail_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann-json")

find_package(NLopt QUIET)
bladesail_require(NLopt_FOUND libnlopt-cxx-dev "NLopt")

find_package(CLI11 QUIET)
bladesail_require(CLI11_FOUND libcli11-dev "CLI11")

find_package(SQLite3 QUIET)
bladesail_require(SQLite3_FOUND libsqlite3-dev "SQLite3")

find_package(OpenMP QUIET COMPONENTS CXX)
bladesail_require(OpenMP_CXX_FOUND "g++ (libgomp)" "OpenMP")

# pagmo2: the NSGA-II driver of Pareto studies (optim/nsga2_driver.cpp).
find_package(pagmo QUIET)
bladesail_require(pagmo_FOUND libpagmo-dev "pagmo2")

find_package(PkgConfig QUIET)
bladesail_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
bladesail_require(IPOPT_FOUND coinor-libipopt-dev "Ipopt")

# xxHash (content hashes of input files, recorded in every result's provenance).
find_path(XXHASH_INCLUDE_DIR xxhash.h)
find_library(XXHASH_LIBRARY xxhash)
set(_xxhash_ok TRUE)
if(NOT XXHASH_INCLUDE_DIR OR NOT XXHASH_LIBRARY)
  set(_xxhash_ok FALSE)
endif()
bladesail_require(_xxhash_ok libxxhash-dev "xxHash")
add_library(bladesail_xxhash INTERFACE)
target_include_directories(bladesail_xxhash INTERFACE ${XXHASH_INCLUDE_DIR})
target_link_libraries(bladesail_xxhash INTERFACE ${XXHASH_LIBRARY})

# SuiteSparse 5.x ships no CMake package: find the libraries and headers directly.
find_path(SUITESPARSE_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
set(_suitesparse_ok TRUE)
if(NOT SUITESPARSE_INCLUDE_DIR)
  set(_suitesparse_ok FALSE)
endif()
set(SUITESPARSE_LIBRARIES "")
foreach(lib klu umfpack cholmod amd colamd btf suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib})
  if(NOT SUITESPARSE_${lib}_LIBRARY)
    set(_suitesparse_ok FALSE)
  endif()
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
bladesail_require(_suitesparse_ok libsuitesparse-dev "SuiteSparse (KLU, UMFPACK, CHOLMOD)")
add_library(bladesail_suitesparse INTERFACE)
target_include_directories(bladesail_suitesparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(bladesail_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES})

if(BLADESAIL_BUILD_TESTS)
  find_package(GTest QUIET)
  bladesail_require(GTest_FOUND libgtest-dev "GoogleTest")
endif()
if(BLADESAIL_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  bladesail_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()
