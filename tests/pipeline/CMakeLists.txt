gcasp_add_test(NAME pipeline_test
  SRCS estimate_dataset_test.cc estimate_study_test.cc segment_examples_test.cc reconstruct_test.cc frame_pipeline_test.cc
       reconstruct_trust_test.cc fuse_test.cc
  DEPS gcasp::pipeline gcasp::synth gcasp::eval nlohmann_json::nlohmann_json)
target_compile_definitions(pipeline_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The report in headless Chromium (Debian's package; skipped where absent): gcasp reconstruct on the bundled
# example capture, then the page's tables, errors and 3D view; its output folder (with a screenshot,
# report.png) is also what the glTF validator checks.
set(GCASP_REPORT_TEST_DIR ${CMAKE_BINARY_DIR}/tests/reconstruct_report)
add_test(NAME reconstruct_report_browser
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/reconstruct_report_browser_test.py $<TARGET_FILE:gcasp>
                 ${PROJECT_SOURCE_DIR} ${GCASP_REPORT_TEST_DIR})
set_tests_properties(reconstruct_report_browser PROPERTIES FIXTURES_SETUP reconstruct_glb SKIP_RETURN_CODE 77)
add_test(NAME gltf_validator_reconstruct
         COMMAND ${PROJECT_SOURCE_DIR}/tests/scene/run_gltf_validator.sh ${GCASP_REPORT_TEST_DIR}
                 ${CMAKE_BINARY_DIR}/node/node_modules/gltf-validator)
set_tests_properties(gltf_validator_reconstruct PROPERTIES FIXTURES_REQUIRED reconstruct_glb SKIP_RETURN_CODE 77)

# gcasp reconstruct as a 2-task Slurm job array, merged by gcasp report, against one process (skipped without a
# Slurm controller: .ci/run starts one with scripts/start_slurm.sh).
add_test(NAME reconstruct_slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reconstruct_slurm_test.sh $<TARGET_FILE:gcasp> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tests/reconstruct_slurm)
set_tests_properties(reconstruct_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
