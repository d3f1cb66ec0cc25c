gcasp_add_test(NAME raycast_test
  SRCS ray_caster_test.cc
  DEPS gcasp::raycast gcasp::mesh)
