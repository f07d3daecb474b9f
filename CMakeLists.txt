cmake_minimum_required(VERSION 3.25)
project(footnav VERSION 0.1.0
        DESCRIPTION "Ground station for foot-mounted inertial navigation (INS / KF / OEKF)"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTNAV_BUILD_GUI "Build the Qt application, window and footnav-cli" ON)
option(FOOTNAV_BUILD_TESTS "Build the tests" ON)
option(FOOTNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FOOTNAV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(FOOTNAV_FUZZ "Build libFuzzer targets (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# One place for the project's warning flags; every target of ours links this.
add_library(footnav_warnings INTERFACE)
target_compile_options(footnav_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FOOTNAV_WARNINGS_AS_ERRORS)
  target_compile_options(footnav_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(nav)

if(FOOTNAV_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Svg PrintSupport LinguistTools Test Concurrent)
  qt_standard_project_setup()
  add_subdirectory(app)
  add_subdirectory(ui)
  add_subdirectory(translations)
endif()

if(FOOTNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Packaging.cmake)
