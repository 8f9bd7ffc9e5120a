# Nadir: operator console and analysis engine for lowering a tethered ground
# robot from a hovering UAV. Top-level build; see README.md for the commands.
cmake_minimum_required(VERSION 3.25)
project(nadir VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release or RelWithDebInfo" FORCE)
endif()

option(NADIR_WERROR "Treat warnings as errors" OFF)
option(NADIR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NADIR_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(NADIR_BUILD_TESTS "Build tests and benchmarks" ON)
option(NADIR_BUILD_CONSOLE "Build the console (needs GLFW, OpenGL, Dear ImGui)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 at -O3 reports false -Wrestrict, -Wstringop-* and -Warray-bounds
  # positives inside std::string's inlined copies (GCC bugs 105329, 105651,
  # 106199); with precompiled headers they are no longer hidden as coming
  # from a system header. Real out-of-bounds accesses are caught at run time
  # by the ASan builds (NADIR_SANITIZE, and the fuzzers in ./dev.sh test).
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread
                      -Wno-array-bounds)
endif()
if(NADIR_WERROR)
  add_compile_options(-Werror)
endif()
if(NADIR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Only the OpenCV modules in use: highgui (and with it Qt) stays out, and so
# does imgcodecs (GDAL, GDCM, ...): images go through engine/image.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(apriltag REQUIRED)
find_package(Threads REQUIRED)

# Every library includes from the project root: "engine/cloud/point_cloud.h".
include_directories(${PROJECT_SOURCE_DIR})

# nadir_module(NAME DIR DEPS...) builds one static library from the .cpp files
# of DIR, so each engine module can be built and tested on its own.
function(nadir_module name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()  # a module whose sources have not been written yet
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# Precompiled headers: the big header-only libraries (GoogleTest, nlohmann
# json, CLI11, OpenCV's core, Eigen, Dear ImGui) were parsed again by every
# file and took about half of a clean build. A group of targets with the same
# flags shares one (REUSE_FROM). Each file still includes what it uses.
set(NADIR_STD_PCH <string> <vector> <memory> <functional> <optional> <map>)
function(nadir_precompile target)
  if(NOT NADIR_FUZZ)  # the fuzzers' instrumented build stays plain
    target_precompile_headers(${target} PRIVATE ${NADIR_STD_PCH} ${ARGN})
  endif()
endfunction()
function(nadir_precompile_like target from)
  if(NOT NADIR_FUZZ)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()

add_subdirectory(engine)
add_subdirectory(mission)
add_subdirectory(db)
add_subdirectory(replay)
add_subdirectory(report)
if(NADIR_BUILD_CONSOLE)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(NADIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
