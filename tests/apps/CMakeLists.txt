# The gcasp executable: --help of every subcommand, exit codes and messages on bad flags and input.
add_test(NAME cli_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke_test.sh $<TARGET_FILE:gcasp>)

# Faults and determinism of the real commands on a tiny synthetic dataset (docs/testing.md, "Hardening: faults and
# determinism"): kill -9 and resume, a full disk (a tmpfs; skipped without root), locks and two processes on one
# folder, and byte-identical results across runs, shards and thread counts.
set(GCASP_FAULTS_REFERENCE ${CMAKE_BINARY_DIR}/tests/faults_reference)
add_test(NAME faults_reference
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh reference $<TARGET_FILE:gcasp> ${PROJECT_SOURCE_DIR}
                 ${GCASP_FAULTS_REFERENCE})
set_tests_properties(faults_reference PROPERTIES FIXTURES_SETUP faults_reference TIMEOUT 300)
foreach(mode kill disk lock determinism)
  add_test(NAME faults_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh ${mode} $<TARGET_FILE:gcasp> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/tests/faults_${mode} ${GCASP_FAULTS_REFERENCE})
  set_tests_properties(faults_${mode} PROPERTIES FIXTURES_REQUIRED faults_reference SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# Exit statuses, signals, flag names in flag errors, damaged results, eval without ground truth and log colours, on
# copies of the bundled example capture (docs/failures.md).
add_test(NAME cli_trust COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trust_test.sh $<TARGET_FILE:gcasp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_trust PROPERTIES TIMEOUT 600)
