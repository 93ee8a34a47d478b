# Command-line tests: the real `lightscope` binary run as a process.
lightscope_test(cli_test cli_test.cpp)
target_compile_definitions(cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(cli_test lightscope)
lightscope_test(tools_cli_test tools_cli_test.cpp)
target_compile_definitions(tools_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(tools_cli_test lightscope)
# The remote subcommands against a real lightscope-server process (tests/server's ServerProcess).
lightscope_test(remote_cli_test remote_cli_test.cpp)
target_link_libraries(remote_cli_test PRIVATE lightscope_server_test_support)
target_compile_definitions(remote_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(remote_cli_test lightscope lightscope-server)
# Views (default, scene cameras, --look-from), exposure and the false-colour legend beside.
lightscope_test(view_cli_test view_cli_test.cpp)
target_compile_definitions(view_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(view_cli_test lightscope)
# The --environment options through real renders.
lightscope_test(environment_cli_test environment_cli_test.cpp)
target_compile_definitions(environment_cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(environment_cli_test lightscope)
