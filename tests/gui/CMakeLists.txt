# GUI tests: the real `nadir` window under Xvfb, driven with xdotool.
add_test(NAME gui_mission
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_mission_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(gui_mission PROPERTIES LABELS gui TIMEOUT 180)
