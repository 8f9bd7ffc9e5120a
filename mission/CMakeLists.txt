# The mission state machine and the interfaces it drives (mission/), and the
# simulator's implementation of those interfaces (mission/sim/).
nadir_module(nadir_mission mission nadir_analysis nadir_image nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
# Real (or recorded) cameras behind the same interfaces (mission/camera/).
nadir_module(nadir_mission_camera mission/camera nadir_mission nadir_tracking nadir_stereo opencv_imgproc)
nadir_module(nadir_mission_sim mission/sim nadir_mission_camera nadir_sim nadir_tracking)
