find_package(OpenMP REQUIRED)
gcasp_add_library(
  NAME raycast
  SRCS
    closest_point_tree.cc
    embree_device.cc
    ray_caster.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh opencv_core
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX)
