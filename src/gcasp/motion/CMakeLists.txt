# Camera motion between the frames of a capture: tracked corners and
# matched features (OpenCV), and projective ICP on the depth.
gcasp_add_library(
  NAME motion
  SRCS
    camera_motion.cc
  PUBLIC_DEPS gcasp::core Eigen3::Eigen
  PRIVATE_DEPS gcasp::geometry opencv_core opencv_imgproc opencv_features2d opencv_video)
