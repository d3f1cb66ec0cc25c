# Refinement of estimates against the observed depth (below pipeline/, above estimate/).
gcasp_add_library(
  NAME refine
  SRCS
    depth_refine.cc
    shape_refine.cc
    support_plane.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh gcasp::shape
  PRIVATE_DEPS gcasp::raycast gcasp_pcl opencv_imgproc)
