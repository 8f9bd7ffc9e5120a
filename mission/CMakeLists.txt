# The mission state machine and the interfaces it drives (mission/), and the
# simulator's implementation of those interfaces (mission/sim/).
nadir_module(nadir_mission mission nadir_analysis nadir_image nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
# Real (or recorded) cameras behind the same interfaces (mission/camera/).
nadir_module(nadir_mission_camera mission/camera nadir_mission nadir_tracking nadir_stereo opencv_imgproc)
# The MAVLink 2 vehicle link over UDP (mission/mavlink/): codec, transport
# and the VehicleLink speaking it.
nadir_module(nadir_mission_mavlink mission/mavlink nadir_mission Threads::Threads)
# The simulated devices, in process or behind the MAVLink link (sim-vehicle).
nadir_module(nadir_mission_sim mission/sim nadir_mission_camera nadir_mission_mavlink nadir_sim nadir_tracking)
nadir_precompile(nadir_mission <nlohmann/json.hpp> <opencv2/core.hpp>)
nadir_precompile_like(nadir_mission_camera nadir_mission)
nadir_precompile_like(nadir_mission_mavlink nadir_mission)
nadir_precompile_like(nadir_mission_sim nadir_mission)
