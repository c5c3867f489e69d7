cmake_minimum_required(VERSION 3.20)
project(biotill VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIOTILL_BUILD_TESTS "Build the test suite" ON)
option(BIOTILL_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BiotillLibrary)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)

# Layers, lowest first. A folder may only link to folders listed before it.
set(BIOTILL_LAYERS common plot imaging curvefit doe geometry dem blades tillage studies)
# Developers may build a subset (e.g. -DBIOTILL_ONLY_LAYERS="common;imaging").
if(BIOTILL_ONLY_LAYERS)
  set(BIOTILL_LAYERS ${BIOTILL_ONLY_LAYERS})
endif()
foreach(layer ${BIOTILL_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

add_subdirectory(cli)

if(BIOTILL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIOTILL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
