include(GoogleTest)

# Helpers shared by the tests: the path of ../shared, skip messages, and an
# analytic SDF tabletop scene with known answers.
add_library(gcasp_test_support STATIC support/test_data.cc support/sdf_scene.cc support/scene_dataset.cc)
target_include_directories(gcasp_test_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(gcasp_test_support PUBLIC gcasp::core gcasp::synth GTest::gtest
                      PRIVATE opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)

# Writes the bundled example capture (see assets/examples/tabletop/MANIFEST.md).
add_executable(make_example_capture support/make_example_capture.cc)
target_link_libraries(make_example_capture PRIVATE gcasp_test_support)
set_target_properties(make_example_capture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# Every include of src/gcasp runs downward to a dependency the module declares.
add_test(NAME include_direction COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_includes.sh ${PROJECT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(mesh)
add_subdirectory(raycast)
add_subdirectory(eval)
add_subdirectory(io)
add_subdirectory(qa)
add_subdirectory(synth)
add_subdirectory(shape)
add_subdirectory(segment)
add_subdirectory(estimate)
add_subdirectory(refine)
add_subdirectory(motion)
add_subdirectory(detect)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(pipeline)
add_subdirectory(apps)
