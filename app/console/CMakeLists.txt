# The operator console `nadir`: the GLFW window and frame loop around nadir_ui,
# on the simulated devices and the SQLite archive.
add_executable(nadir ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(nadir PRIVATE nadir_ui nadir_mission_sim nadir_db)
