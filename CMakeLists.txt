cmake_minimum_required(VERSION 3.22)
project(bladesail VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLADESAIL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BLADESAIL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(BLADESAIL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(BLADESAIL_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; ASan + UBSan)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

add_compile_options(-Wall -Wextra -Wpedantic)
if(BLADESAIL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BLADESAIL_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-dev, "
                        "libomp-dev; `make fuzz` installs them)")
  endif()
  # Coverage for libFuzzer in every library; sanitizer reports abort (a finding).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BLADESAIL_SANITIZE)
  add_compile_options(-fsanitize=${BLADESAIL_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${BLADESAIL_SANITIZE})
endif()

# Where the bundled data lives, for tests and for the demo.
set(BLADESAIL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)
add_subdirectory(optim)

if(BLADESAIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLADESAIL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
