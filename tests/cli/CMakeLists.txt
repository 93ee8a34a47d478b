# Command-line tests: the real `lightscope` binary run as a process.
lightscope_test(cli_test cli_test.cpp)
target_compile_definitions(cli_test PRIVATE LIGHTSCOPE_CLI="$<TARGET_FILE:lightscope>")
add_dependencies(cli_test lightscope)
