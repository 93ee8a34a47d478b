# Owns the ctest registration of the Node end-to-end tests: test_node_client.mjs (native gRPC)
# and test_grpc_web_bridge.mjs (gRPC-Web through the HTTP port). Their npm packages come from
# scripts/npm-install.sh (npm ci in this folder), run before ctest.
find_program(LIGHTSCOPE_NODE node)

function(lightscope_node_test name file)
  if(NOT LIGHTSCOPE_NODE)
    add_test(NAME ${name}
             COMMAND sh -c "echo '${name}: node not found: install Node.js 20 and npm (scripts/setup-debian.sh), then scripts/npm-install.sh' >&2; exit 1")
  else()
    add_test(NAME ${name} COMMAND ${LIGHTSCOPE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "LIGHTSCOPE_SERVER=$<TARGET_FILE:lightscope-server>;LIGHTSCOPE_CLI=$<TARGET_FILE:lightscope>")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "server;node")
endfunction()

lightscope_node_test(server_node_client test_node_client.mjs)
lightscope_node_test(server_grpc_web_bridge test_grpc_web_bridge.mjs)
