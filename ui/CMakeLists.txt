# Dear ImGui views of the console (mission panel, scene and 3D views, alarms,
# vehicle and tracking panels) over GLFW + OpenGL 3, and the window-free
# models they draw (unit-tested in tests/ui).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)

file(GLOB ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nadir_ui STATIC ${ui_sources})
# The views draw MissionControl and the model; supervisor mode lists the
# archive's missions (db) and plays them back (replay, report).
# --stereo-settings is checked with the stereo settings parser.
set(ui_deps nadir_mission nadir_replay nadir_report nadir_db nadir_stereo)
target_link_libraries(nadir_ui PUBLIC ${ui_deps} CLI11::CLI11 PkgConfig::IMGUI glfw OpenGL::GL
                      ${CMAKE_DL_LIBS})
# ImGui, GLFW and GL headers are third-party: never let their warnings fail -Werror.
get_target_property(imgui_includes PkgConfig::IMGUI INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(nadir_ui SYSTEM PUBLIC ${imgui_includes})
nadir_precompile(nadir_ui <imgui.h> <nlohmann/json.hpp> <opencv2/core.hpp>)
