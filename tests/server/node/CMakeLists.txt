# Owns the ctest registration of the Node client's end-to-end test (test_node_client.mjs). Its npm
# packages come from scripts/npm-install.sh (npm ci in this folder), run before ctest.
find_program(LIGHTSCOPE_NODE node)

if(NOT LIGHTSCOPE_NODE)
  add_test(NAME server_node_client
           COMMAND sh -c "echo 'server_node_client: node not found: install Node.js 20 and npm (scripts/setup-debian.sh), then scripts/npm-install.sh' >&2; exit 1")
else()
  add_test(NAME server_node_client
           COMMAND ${LIGHTSCOPE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/test_node_client.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(server_node_client PROPERTIES
    ENVIRONMENT "LIGHTSCOPE_SERVER=$<TARGET_FILE:lightscope-server>;LIGHTSCOPE_CLI=$<TARGET_FILE:lightscope>")
endif()
set_tests_properties(server_node_client PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "server;node")
