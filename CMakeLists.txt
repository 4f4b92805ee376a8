cmake_minimum_required(VERSION 3.20)
project(autonovi_sumo VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Sanitizers: a comma-separated list for -fsanitize= (address,undefined;
# address; undefined; leak), or ON (= address,undefined) / OFF.
set(AUTONOVI_SANITIZE "OFF" CACHE STRING
    "Sanitizers to build with: OFF, ON (= address,undefined) or a list such as address,undefined")
# libFuzzer targets (tests/fuzz/), clang only: every library is built with
# coverage instrumentation (-fsanitize=fuzzer-no-link).
option(AUTONOVI_FUZZ "Build the libFuzzer targets of the file readers (clang)" OFF)
option(AUTONOVI_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AUTONOVI_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
set(AUTONOVI_SANITIZERS "")
if(AUTONOVI_SANITIZE MATCHES "^(ON|On|on|TRUE|True|true|YES|yes|1)$")
  set(AUTONOVI_SANITIZERS "address,undefined")
elseif(NOT AUTONOVI_SANITIZE MATCHES "^(OFF|Off|off|FALSE|False|false|NO|no|0|)$")
  string(REPLACE ";" "," AUTONOVI_SANITIZERS "${AUTONOVI_SANITIZE}")
  if(NOT AUTONOVI_SANITIZERS MATCHES "^[a-z-]+(,[a-z-]+)*$")
    message(FATAL_ERROR "AUTONOVI_SANITIZE='${AUTONOVI_SANITIZE}': expected ON, OFF or a list such as address,undefined")
  endif()
endif()
if(AUTONOVI_SANITIZERS)
  message(STATUS "Sanitizers: ${AUTONOVI_SANITIZERS}")
  add_compile_options(-fsanitize=${AUTONOVI_SANITIZERS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${AUTONOVI_SANITIZERS})
  if(AUTONOVI_SANITIZERS MATCHES "undefined")
    # Undefined behaviour aborts the program (a test or fuzz run fails) instead
    # of printing and going on.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(AUTONOVI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AUTONOVI_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(SUMO REQUIRED PATHS /usr/share/sumo/cmake NO_DEFAULT_PATH)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Source root on the include path: headers are included as "controller/foo.h".
set(AUTONOVI_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# Where networks, routes, scenarios and profiles are found at run time.
add_compile_definitions(AUTONOVI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(dynamics)
add_subdirectory(controller)
add_subdirectory(bridge)
add_subdirectory(experiments)

if(AUTONOVI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(AUTONOVI_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
