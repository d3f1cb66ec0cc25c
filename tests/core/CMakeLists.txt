gcasp_add_test(NAME core_test
  SRCS category_test.cc camera_test.cc sim3_test.cc nocs_test.cc backproject_test.cc
       file_util_test.cc frame_test.cc resources_test.cc tensor_file_test.cc output_path_test.cc
  DEPS gcasp::core)
