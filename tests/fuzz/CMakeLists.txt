# libFuzzer targets for the cloud file readers, the image decoder and the
# MAVLink parser (only with -DNADIR_FUZZ=ON and clang). dev.sh finds the
# targets by the add_nadir_fuzzer lines below and
# runs build-fuzz/fuzz/<target> on a copy of tests/fuzz/seeds/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NADIR_FUZZ needs clang: configure with CC=clang CXX=clang++")
endif()

# The readers are compiled again with coverage instrumentation and sanitizers
# (linking the plain nadir_cloud would fuzz blind).
set(NADIR_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
file(GLOB nadir_fuzz_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/engine/cloud/*.cpp ${PROJECT_SOURCE_DIR}/engine/common/*.cpp)
add_library(nadir_cloud_fuzzing STATIC ${nadir_fuzz_sources})
target_compile_options(nadir_cloud_fuzzing PRIVATE -fsanitize=fuzzer-no-link ${NADIR_FUZZ_FLAGS})

# The image decoder, instrumented the same way (libpng and libjpeg-turbo
# themselves are the system's, uninstrumented).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
file(GLOB nadir_image_fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/image/*.cpp)
add_library(nadir_image_fuzzing STATIC ${nadir_image_fuzz_sources})
target_compile_options(nadir_image_fuzzing PRIVATE -fsanitize=fuzzer-no-link ${NADIR_FUZZ_FLAGS})
target_link_libraries(nadir_image_fuzzing PUBLIC nadir_cloud_fuzzing opencv_core PNG::PNG JPEG::JPEG)

# The MAVLink codec and the ground station's protocol (no sockets, no threads).
set(nadir_mavlink_fuzz_sources
    ${PROJECT_SOURCE_DIR}/mission/vehicle_link.cpp
    ${PROJECT_SOURCE_DIR}/engine/common/printable_text.cpp)
foreach(f mavlink_crc message_table payload frame parser messages sim_robot_report
          link_quality_meter ground_link ground_link_commands)
  list(APPEND nadir_mavlink_fuzz_sources ${PROJECT_SOURCE_DIR}/mission/mavlink/${f}.cpp)
endforeach()
add_library(nadir_mavlink_fuzzing STATIC ${nadir_mavlink_fuzz_sources})
target_compile_options(nadir_mavlink_fuzzing PRIVATE -fsanitize=fuzzer-no-link ${NADIR_FUZZ_FLAGS})
target_link_libraries(nadir_mavlink_fuzzing PUBLIC nlohmann_json::nlohmann_json)

# add_nadir_fuzzer(NAME SOURCE [LIBRARY]) builds one libFuzzer executable
# into ${CMAKE_BINARY_DIR}/fuzz, linked with the instrumented LIBRARY
# (default: the cloud readers).
function(add_nadir_fuzzer name source)
  set(library nadir_cloud_fuzzing)
  if(ARGC GREATER 2)
    set(library ${ARGV2})
  endif()
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${NADIR_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${NADIR_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${library})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

add_nadir_fuzzer(fuzz_thesis_reader fuzz_thesis_reader.cpp nadir_cloud_fuzzing)
add_nadir_fuzzer(fuzz_ply_reader fuzz_ply_reader.cpp nadir_cloud_fuzzing)
add_nadir_fuzzer(fuzz_image_decoder fuzz_image_decoder.cpp nadir_image_fuzzing)
add_nadir_fuzzer(fuzz_mavlink_parser fuzz_mavlink_parser.cpp nadir_mavlink_fuzzing)
