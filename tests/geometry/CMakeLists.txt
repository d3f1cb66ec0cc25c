gcasp_add_test(NAME geometry_test
  SRCS similarity_test.cc box3d_test.cc ransac_test.cc
  DEPS gcasp::geometry)
