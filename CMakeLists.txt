cmake_minimum_required(VERSION 3.25)
project(strale VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STRALE_BUILD_TESTS "Build the tests" ON)
option(STRALE_BUILD_BENCH "Build the benchmarks" ON)

# Every Strale target links this for one set of warnings.
add_library(strale_options INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation (GCC PR 105651).
target_compile_options(strale_options INTERFACE -Wall -Wextra -Wno-unused-parameter -Wno-restrict)
target_include_directories(strale_options INTERFACE ${CMAKE_SOURCE_DIR}/src)

# Where the shipped include files (colors.inc, ...) live in the source tree; the renderer also
# looks beside its executable's ../share/strale/include once installed.
set(STRALE_SHARE_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/share/strale/include)

find_package(Threads REQUIRED)

add_subdirectory(src)

if(STRALE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(STRALE_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

install(DIRECTORY share/strale DESTINATION share)
