# The mission state machine and the interfaces it drives.
nadir_module(nadir_mission mission nadir_analysis nadir_sim nadir_tracking nlohmann_json::nlohmann_json)
