# PCL's io library (PLY reading) only here, to check that the exports open
# in PCL: it drags in VTK, Qt and GL, so no library of src/ links it. Found
# as a plain library: find_package(PCL COMPONENTS io) would look for all of
# VTK again and clash with the VTK components found in Dependencies.cmake.
find_library(GCASP_PCL_IO_LIBRARY NAMES pcl_io REQUIRED)
gcasp_add_test(NAME scene_test
  SRCS scene_test.cc ../render/tabletop_meshes.cc
  DEPS gcasp::scene gcasp::io gcasp::mesh assimp::assimp nlohmann_json::nlohmann_json)
target_link_libraries(scene_test PRIVATE ${GCASP_PCL_IO_LIBRARY} gcasp_pcl)

# The Khronos glTF validator on the .glb files gcasp writes: write_test_glb
# writes them (fixture), the validator (npm package gltf-validator, installed
# by .ci/run into <build>/node) checks them; skipped when node or the
# validator is absent.
add_executable(write_test_glb write_test_glb.cc ../render/tabletop_meshes.cc)
target_link_libraries(write_test_glb PRIVATE gcasp::scene gcasp::io gcasp_test_support)
set_target_properties(write_test_glb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(GCASP_GLB_TEST_DIR ${CMAKE_BINARY_DIR}/tests/gltf_validator)
add_test(NAME gltf_validator_write_files COMMAND write_test_glb ${GCASP_GLB_TEST_DIR}
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(gltf_validator_write_files PROPERTIES
  FIXTURES_SETUP gltf_files ENVIRONMENT "GCASP_SHARED_DIR=${GCASP_SHARED_DIR}")
add_test(NAME gltf_validator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.sh ${GCASP_GLB_TEST_DIR}
                 ${CMAKE_BINARY_DIR}/node/node_modules/gltf-validator)
set_tests_properties(gltf_validator PROPERTIES FIXTURES_REQUIRED gltf_files SKIP_RETURN_CODE 77)
