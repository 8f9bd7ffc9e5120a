# GUI tests: the real `nadir` window under Xvfb, driven with xdotool.
# gui_mission flies a whole mission and leaves its archive for gui_replay,
# which replays it in supervisor mode (the gui_archive fixture orders them).
# Exit status 77: a tool (Xvfb, xdotool, ImageMagick, sqlite3, python3) is missing.
add_test(NAME gui_mission
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_mission_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_mission PROPERTIES LABELS gui TIMEOUT 300 SKIP_RETURN_CODE 77
                     FIXTURES_SETUP gui_archive)
add_test(NAME gui_replay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_replay_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_replay PROPERTIES LABELS gui TIMEOUT 180 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED gui_archive)
# gui_lost_quit: at 1024x700, a camera that never sees the marker (lost robot
# shown as lost, its search archived), then Ctrl+Q mid-mission confirmed
# (the archive says interrupted).
add_test(NAME gui_lost_quit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_lost_quit_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_lost_quit PROPERTIES LABELS gui TIMEOUT 180 SKIP_RETURN_CODE 77)
# gui_full_disk: an archive that fills up; the mission stops itself and the
# console exits 1 with one line (issue 13).
add_test(NAME gui_full_disk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_full_disk_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_full_disk PROPERTIES LABELS gui TIMEOUT 180 SKIP_RETURN_CODE 77)
# gui_resurvey: no site from the first hover (seed 1); R re-surveys and the
# second survey proposes one (issue 10).
add_test(NAME gui_resurvey
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_resurvey_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_resurvey PROPERTIES LABELS gui TIMEOUT 180 SKIP_RETURN_CODE 77)
