cmake_minimum_required(VERSION 3.21)
project(FlutterLab VERSION 0.1.0 LANGUAGES CXX)

# One language standard for the whole program: Qwt 6.1.4's headers do not compile as C++20
# with g++ 12 (qwt_series_store.h), so everything, core included, is C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLUTTERLAB_BUILD_UI "Build the Qt/Qwt UI library and the flutterlab executable" ON)
option(FLUTTERLAB_BUILD_TESTS "Build the GoogleTest executables" ON)
option(FLUTTERLAB_BUILD_BENCH "Build the Google Benchmark executable" OFF)
option(FLUTTERLAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FLUTTERLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # core/io/Json.cpp reads JSON with it

# Version and git hash, baked in at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE FLUTTERLAB_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT FLUTTERLAB_GIT_HASH)
  set(FLUTTERLAB_GIT_HASH "unknown")
endif()

# The version and git hash as a header generated into the build tree (never in the sources):
# #include "flutterlab/Version.h" from db/, ui/ and app/ (target flutter_version).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/Version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/flutterlab/Version.h @ONLY)
add_library(flutter_version INTERFACE)
target_include_directories(flutter_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Where the shared reference data (NASA frames) live; tests read them from there.
set(FLUTTERLAB_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding the project's shared reference data (data/mcalister/ ...)")

add_subdirectory(core)
add_subdirectory(db)
# Live acquisition (daq/, library flutter_daq): libsigrok's C API, found through pkg-config.
# Built by default when libsigrok is installed; core/ never depends on it.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBSIGROK QUIET IMPORTED_TARGET libsigrok>=0.5)
endif()
option(FLUTTERLAB_BUILD_DAQ "Build the live-acquisition library flutter_daq (needs libsigrok)"
       ${LIBSIGROK_FOUND})
if(FLUTTERLAB_BUILD_DAQ)
  if(NOT LIBSIGROK_FOUND)
    message(FATAL_ERROR "FLUTTERLAB_BUILD_DAQ is ON but pkg-config finds no libsigrok >= 0.5 "
                        "(Debian: libsigrok-dev)")
  endif()
  add_subdirectory(daq)
endif()
if(FLUTTERLAB_BUILD_UI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test)
  find_package(Qwt 6.1 REQUIRED)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()
if(FLUTTERLAB_BUILD_TESTS OR FLUTTERLAB_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()
