cmake_minimum_required(VERSION 3.25)
project(fandeck VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Touch-table fan deck: gesture daemon and UI physics")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FANDECK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(FANDECK_TESTS "Build the Catch2 tests" ON)
option(FANDECK_BENCH "Build the bench-* programs" ON)
option(FANDECK_FUZZ "Build the libFuzzer targets (clang; tests/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FANDECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FANDECK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)

# One library per folder; dependencies point down the data flow only:
# physics, gestures  <-  renderer (physics' snapshot)  <-  daemon (everything).
add_subdirectory(physics)
add_subdirectory(gestures)
add_subdirectory(renderer)
add_subdirectory(daemon)
add_subdirectory(udev)
include(cmake/packaging.cmake)  # install layout, unit, udev rule, CPack DEB

if(FANDECK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FANDECK_BENCH)
  add_subdirectory(bench)
endif()
