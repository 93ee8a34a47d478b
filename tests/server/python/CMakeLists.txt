# Owns the ctest registration of the Python client's end-to-end tests (test_python_client.py,
# test_client_calls.py), of its example scripts (clients/python/examples, run by
# test_examples.py) and of the Blender add-on's headless test (tests/blender): Debian's Python
# (python3-grpcio, python3-protobuf) and Debian's Blender run them against the built server.
set(LIGHTSCOPE_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with grpcio and protobuf for the Python client test (not a pyenv one)")
find_program(LIGHTSCOPE_BLENDER blender)

set(lightscope_python_env
    "LIGHTSCOPE_SERVER=$<TARGET_FILE:lightscope-server>;LIGHTSCOPE_CLI=$<TARGET_FILE:lightscope>;LIGHTSCOPE_PYTHON_PROTO=${LIGHTSCOPE_PYTHON_PROTO_DIR};PYTHONDONTWRITEBYTECODE=1")

# lightscope_python_test(NAME SCRIPT): runs SCRIPT with LIGHTSCOPE_TEST_PYTHON, or a test that
# fails saying what is missing.
function(lightscope_python_test name script)
  if(NOT DEFINED LIGHTSCOPE_PYTHON_PROTO_DIR)
    # proto/CMakeLists.txt sets it when grpc_python_plugin exists (protobuf-compiler-grpc).
    add_test(NAME ${name}
             COMMAND sh -c "echo '${name}: no Python stubs: grpc_python_plugin was not found at configure time (Debian package protobuf-compiler-grpc)' >&2; exit 1")
  elseif(NOT EXISTS ${LIGHTSCOPE_TEST_PYTHON})
    add_test(NAME ${name}
             COMMAND sh -c "echo '${name}: ${LIGHTSCOPE_TEST_PYTHON} not found (Debian python3 python3-grpcio python3-protobuf)' >&2; exit 1")
  else()
    add_test(NAME ${name} COMMAND ${LIGHTSCOPE_TEST_PYTHON} ${script}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${lightscope_python_env}")
  endif()
  # Two cores: the server and the CLI renders each use every core.
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "server;python")
endfunction()

lightscope_python_test(server_python_client ${CMAKE_CURRENT_SOURCE_DIR}/test_python_client.py)
lightscope_python_test(server_python_client_calls
                       ${CMAKE_CURRENT_SOURCE_DIR}/test_client_calls.py)
lightscope_python_test(server_python_examples ${CMAKE_CURRENT_SOURCE_DIR}/test_examples.py)

# Blender's user folders go to the build tree, so that the test's add-on install leaves $HOME
# alone. Without Blender the test says so and is reported as skipped.
if(LIGHTSCOPE_BLENDER AND DEFINED LIGHTSCOPE_PYTHON_PROTO_DIR)
  add_test(NAME server_blender_addon
           COMMAND ${LIGHTSCOPE_BLENDER} -b --factory-startup --python-exit-code 1
                   --python ${PROJECT_SOURCE_DIR}/tests/blender/test_addon.py)
  set_tests_properties(server_blender_addon PROPERTIES ENVIRONMENT
    "BLENDER_USER_SCRIPTS=${CMAKE_CURRENT_BINARY_DIR}/blender-user/scripts;BLENDER_USER_CONFIG=${CMAKE_CURRENT_BINARY_DIR}/blender-user/config;${lightscope_python_env}")
else()
  add_test(NAME server_blender_addon
           COMMAND sh -c "echo 'server_blender_addon: SKIPPED: blender (Debian package blender) or the Python stubs were not found at configure time'; exit 77")
  set_tests_properties(server_blender_addon PROPERTIES SKIP_RETURN_CODE 77)
endif()
set_tests_properties(server_blender_addon PROPERTIES TIMEOUT 300 PROCESSORS 2
                     LABELS "server;python;blender")
