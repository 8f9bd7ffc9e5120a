# Executables: the headless tool nadir-cli (the console nadir comes with the ui).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_sources)
  add_executable(nadir-cli ${cli_sources})
  target_link_libraries(nadir-cli PRIVATE nadir_analysis nadir_image nadir_sim nadir_tracking nadir_mission_sim nadir_db nadir_replay nadir_report nadir_experiments CLI11::CLI11)
  # Only the shared libraries a symbol is taken from are loaded at start.
  target_link_options(nadir-cli PRIVATE -Wl,--as-needed)
  nadir_precompile(nadir-cli <CLI/CLI.hpp> <nlohmann/json.hpp> <opencv2/core.hpp>)
endif()
if(NADIR_BUILD_CONSOLE)
  add_subdirectory(console)
endif()
