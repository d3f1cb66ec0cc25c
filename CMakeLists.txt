cmake_minimum_required(VERSION 3.25)
project(gcasp VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Category-level object shape and pose estimation with semantic primitives")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(GCASP_BUILD_TESTS "Build the unit tests" ON)
# Hardening builds, each in a build folder of its own (scripts/run_sanitizers.sh, scripts/run_fuzzers.sh).
option(GCASP_SANITIZE "Compile everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GCASP_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Sanitizers)
include(Dependencies)
include(GcaspHelpers)

# Where tests find the real third-party data (absent on a user's clone: tests skip).
set(GCASP_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with data/ and fixtures/ of real third-party data used by tests")

add_subdirectory(src/gcasp)
add_subdirectory(apps)
if(GCASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GCASP_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
