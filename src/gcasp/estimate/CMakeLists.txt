gcasp_add_library(
  NAME estimate
  SRCS
    primitives.cc
    descriptor.cc
    shape_from_primitives.cc
    object_estimator.cc
    oracle_labels.cc
  PUBLIC_DEPS gcasp::core gcasp::geometry gcasp::mesh gcasp::shape gcasp::segment Eigen3::Eigen)
