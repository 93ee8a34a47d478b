# Command-line tests: the real `lightscope` binary run as a process.
lightscope_test(cli_test cli_test.cpp)
target_compile_definitions(cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(cli_test lightscope)
lightscope_test(tools_cli_test tools_cli_test.cpp)
target_compile_definitions(tools_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(tools_cli_test lightscope)
# The remote subcommands against a real lightscope-server process (server_process.cpp).
lightscope_test(remote_cli_test remote_cli_test.cpp server_process.cpp)
target_compile_definitions(remote_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>"
  LIGHTSCOPE_SERVER_BIN="$<TARGET_FILE:lightscope-server>")
add_dependencies(remote_cli_test lightscope lightscope-server)
