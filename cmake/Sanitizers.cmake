# GCASP_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer for every target of the build folder (GCC or
# clang); any UB report aborts (-fno-sanitize-recover), so a test with UB fails.
# GCASP_BUILD_FUZZERS: the same, plus libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) of the
# libraries; the fuzz targets of tests/fuzz link libFuzzer's main (-fsanitize=fuzzer). Needs clang.
# Only what a target built needs gets compiled: scripts/run_fuzzers.sh builds the fuzz targets alone.
if(GCASP_SANITIZE OR GCASP_BUILD_FUZZERS)
  set(gcasp_sanitizers address,undefined,float-cast-overflow,float-divide-by-zero)
  # -O1 -g1 (line tables) after the build type's flags: half the compile time of -O2 -g (measured on
  # io/capture.cc with GCC: 34 s against 16 s of CPU), and reports still name file and line.
  set(gcasp_sanitize_flags -fsanitize=${gcasp_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  if(GCASP_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "GCASP_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 "
                          "-DCMAKE_C_COMPILER=clang-14")
    endif()
    list(APPEND gcasp_sanitize_flags -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${gcasp_sanitize_flags})
  add_link_options(-fsanitize=${gcasp_sanitizers})
endif()
