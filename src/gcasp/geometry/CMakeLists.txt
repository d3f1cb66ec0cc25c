gcasp_add_library(
  NAME geometry
  SRCS
    similarity.cc
    box3d.cc
  PUBLIC_DEPS gcasp::core Eigen3::Eigen)
