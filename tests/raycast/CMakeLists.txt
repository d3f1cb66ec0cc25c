gcasp_add_test(NAME raycast_test
  SRCS closest_point_tree_test.cc ray_caster_test.cc
  DEPS gcasp::raycast gcasp::mesh)
