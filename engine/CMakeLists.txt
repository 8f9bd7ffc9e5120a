# The engine: point clouds, terrain analysis, cables, tracking, stereo and the
# simulated world. Knows nothing of missions, windows or databases.
nadir_module(nadir_common  engine/common)
# Image files (PNG, JPEG) through libpng and libjpeg-turbo: OpenCV's imgcodecs
# loads GDAL, GDCM and more into every binary that links it.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
nadir_module(nadir_image   engine/image   nadir_common opencv_core PNG::PNG JPEG::JPEG)
nadir_module(nadir_cloud   engine/cloud   nadir_common)
nadir_module(nadir_terrain engine/terrain nadir_cloud Eigen3::Eigen)
nadir_module(nadir_cables  engine/cables  nadir_cloud)
nadir_module(nadir_analysis engine/analysis nadir_terrain nadir_cables nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
# Cameras and frame sources: camera models, V4L2, image folders, reconnection.
nadir_module(nadir_camera  engine/camera  nadir_common nadir_image opencv_core opencv_imgproc Threads::Threads)
# The tag detector and the robot tracker.
nadir_module(nadir_tracking engine/tracking nadir_camera apriltag::apriltag opencv_core opencv_imgproc opencv_calib3d Eigen3::Eigen Threads::Threads)
nadir_module(nadir_stereo  engine/stereo  nadir_cloud opencv_core opencv_imgproc opencv_calib3d)
nadir_module(nadir_sim     engine/sim     nadir_cloud nadir_stereo nlohmann_json::nlohmann_json apriltag::apriltag opencv_core opencv_imgproc Eigen3::Eigen)
nadir_module(nadir_experiments engine/experiments nadir_sim nadir_analysis nadir_tracking)
nadir_precompile(nadir_sim <nlohmann/json.hpp> <opencv2/core.hpp> <Eigen/Core>)
# The renderer's per-pixel loops (square roots of sums of squares, divisions
# under conditions) vectorise only without errno and FP traps; neither flag
# changes a value.
# Not the precompiled header's flags, so that file goes without it.
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/sim/vector_loops.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math" SKIP_PRECOMPILE_HEADERS ON)
