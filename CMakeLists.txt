cmake_minimum_required(VERSION 3.18)
project(motionstyle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOTIONSTYLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MOTIONSTYLE_BUILD_BENCH "Build the benchmarks" ON)
option(MOTIONSTYLE_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Threads REQUIRED)
# Found here, at the top, so that their imported targets are visible in every folder.
find_package(Torch REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
# Debian builds cpp-httplib as a shared library (with its header's compile flags in pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# Our own code builds with warnings as errors; third-party headers are included as SYSTEM.
function(motionstyle_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

add_subdirectory(core)
add_subdirectory(client)
add_subdirectory(server)
if(MOTIONSTYLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOTIONSTYLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOTIONSTYLE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
