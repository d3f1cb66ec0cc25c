gcasp_add_test(NAME refine_test
  SRCS depth_refine_test.cc refine_internal_test.cc shape_refine_test.cc support_plane_test.cc
  DEPS gcasp::refine gcasp::mesh gcasp::shape)
target_compile_definitions(refine_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
