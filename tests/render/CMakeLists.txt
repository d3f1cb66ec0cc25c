gcasp_add_test(NAME render_test
  SRCS render_test.cc tabletop_meshes.cc
  DEPS gcasp::render gcasp::scene gcasp::raycast gcasp::mesh opencv_imgcodecs opencv_imgproc)
target_compile_definitions(render_test PRIVATE GCASP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
