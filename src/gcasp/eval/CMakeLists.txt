gcasp_add_library(
  NAME eval
  SRCS
    box_iou.cc
    pose_error.cc
    map.cc
    eval_input.cc
    chamfer.cc
  PUBLIC_DEPS gcasp::core gcasp::geometry Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json gcasp_pcl)
