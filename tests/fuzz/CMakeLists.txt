# libFuzzer targets, one per reader of untrusted input (GCASP_BUILD_FUZZERS; scripts/run_fuzzers.sh builds and
# runs them). Each links only the module of its reader. Seeds: corpus/<target without _fuzzer>/.
# ctest runs every target once over its seeds (fuzz_<name>_seeds): the regression inputs kept there stay fixed.
set(GCASP_FUZZERS)
function(gcasp_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARG_DEPS} glog::glog)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz_${name}_seeds COMMAND ${name}_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # The leak suppressions of run_fuzzers.sh; the scratch folders in the build folder.
  set(environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
                  "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(fuzz_${name}_seeds PROPERTIES ENVIRONMENT "${environment}")
  set(GCASP_FUZZERS ${GCASP_FUZZERS} ${name}_fuzzer PARENT_SCOPE)
endfunction()

gcasp_add_fuzzer(capture DEPS gcasp::io opencv_imgcodecs)
gcasp_add_fuzzer(detections DEPS gcasp::io)
gcasp_add_fuzzer(nocs_meta DEPS gcasp::io)
gcasp_add_fuzzer(nocs_image DEPS gcasp::io)
gcasp_add_fuzzer(nocs_frame DEPS gcasp::io)
gcasp_add_fuzzer(eval_input DEPS gcasp::eval)
gcasp_add_fuzzer(mesh DEPS gcasp::mesh)
# The manifest readers without the rest of shape/ and segment/ (libtorch): their own source files.
add_library(gcasp_fuzz_manifests STATIC ${PROJECT_SOURCE_DIR}/src/gcasp/shape/shape_manifest.cc
                                        ${PROJECT_SOURCE_DIR}/src/gcasp/segment/segmentation_manifest.cc
                                        ${PROJECT_SOURCE_DIR}/src/gcasp/segment/segment_input.cc)
target_include_directories(gcasp_fuzz_manifests PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gcasp_fuzz_manifests PUBLIC gcasp::core PRIVATE nlohmann_json::nlohmann_json)
gcasp_add_fuzzer(shape_manifest DEPS gcasp_fuzz_manifests)
gcasp_add_fuzzer(segmentation_manifest DEPS gcasp_fuzz_manifests)

# The weights files' parser (core, without libtorch).
gcasp_add_fuzzer(weights DEPS gcasp::core)

add_custom_target(gcasp_fuzzers DEPENDS ${GCASP_FUZZERS})
