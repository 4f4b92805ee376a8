cmake_minimum_required(VERSION 3.20)
project(autonovi_sumo VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(AUTONOVI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTONOVI_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AUTONOVI_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
if(AUTONOVI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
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
