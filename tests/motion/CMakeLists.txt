gcasp_add_test(NAME motion_test
  SRCS camera_motion_test.cc
  DEPS gcasp::motion gcasp::synth)
