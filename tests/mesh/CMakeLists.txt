gcasp_add_test(NAME mesh_test
  SRCS triangle_mesh_test.cc mesh_io_test.cc mesh_check_test.cc marching_cubes_test.cc
       sdf_grid_test.cc simplify_test.cc
  DEPS gcasp::mesh)
target_compile_definitions(mesh_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
