gcasp_add_test(NAME estimate_test
  SRCS estimate_test.cc
  DEPS gcasp::estimate gcasp::shape gcasp::geometry)
