# Tests: one GoogleTest executable per folder (tests/<name>/*.cpp), registered
# with CTest; benchmarks in tests/bench and fuzz targets in tests/fuzz.
find_package(GTest REQUIRED)

# Shared helpers for tests and benchmarks: synthetic clouds built in code.
nadir_module(nadir_test_support tests/support nadir_cloud)
# Every test shares the support library's precompiled headers (same flags).
target_link_libraries(nadir_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json opencv_core)
target_compile_definitions(nadir_test_support PRIVATE
  NADIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NADIR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
nadir_precompile(nadir_test_support <gtest/gtest.h> <nlohmann/json.hpp> <opencv2/core.hpp>
                 <filesystem>)

# nadir_test(NAME LIBS...) builds tests/NAME/*.cpp into test_NAME.
function(nadir_test name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} nadir_test_support GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    NADIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NADIR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  # Tests land beside the binaries they check, but must not be mistaken for
  # them: they go to build/tests.
  set_target_properties(test_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  nadir_precompile_like(test_${name} nadir_test_support)
  # The tests themselves at -O1: a quarter less compile time, and the code
  # they check is in the libraries, at the build's level. (Benchmarks and
  # the support library, which they share, stay at the build's level.)
  target_compile_options(test_${name} PRIVATE -O1)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS ${name})
endfunction()
include(GoogleTest)

nadir_test(cloud nadir_cloud)
nadir_test(terrain nadir_terrain)
nadir_test(cables nadir_cables nadir_experiments)
nadir_test(analysis nadir_analysis)
nadir_test(stereo nadir_stereo nadir_mission_camera nadir_image)
nadir_test(sim nadir_sim)
nadir_test(camera nadir_camera)
nadir_test(tracking nadir_tracking nadir_experiments)
nadir_test(cli nadir_analysis nadir_image)
nadir_test(image nadir_image)
nadir_test(mission nadir_mission_sim nadir_mission_camera nadir_experiments)
nadir_test(db nadir_db nadir_mission_sim)
nadir_test(replay nadir_replay nadir_report nadir_db nadir_mission_sim)
nadir_test(experiments nadir_experiments)
nadir_test(mavlink nadir_mission_mavlink nadir_mission_sim)
# Whole missions over a loopback socket against sim-vehicle: a minute of
# wall time (real-time flight). Label mavlink_e2e: `ctest -LE mavlink_e2e`.
nadir_test(mavlink_e2e nlohmann_json::nlohmann_json nadir_db)
if(NADIR_BUILD_CONSOLE)
  nadir_test(ui nadir_ui)
  add_subdirectory(gui)
endif()

add_subdirectory(bench)
if(NADIR_FUZZ)
  add_subdirectory(fuzz)
endif()

# These suites run the real binaries.
foreach(t test_cli test_sim test_experiments test_mavlink test_mavlink_e2e test_stereo test_db)
  if(TARGET ${t})
    add_dependencies(${t} nadir-cli)
  endif()
endforeach()
# test_cli also runs the console without a display (issue 13, item 13).
if(TARGET test_cli AND TARGET nadir)
  add_dependencies(test_cli nadir)
endif()
