gcasp_add_test(NAME refine_test
  SRCS depth_refine_test.cc
  DEPS gcasp::refine gcasp::mesh)
