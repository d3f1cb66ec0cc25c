# The gcasp executable: --help of every subcommand, exit codes and messages on bad flags and input.
add_test(NAME cli_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke_test.sh $<TARGET_FILE:gcasp>)
