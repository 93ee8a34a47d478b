# Owns the ctest registration of the Python client's end-to-end test (test_python_client.py):
# Debian's Python (python3-grpcio, python3-protobuf) runs it against the built server and CLI.
set(LIGHTSCOPE_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with grpcio and protobuf for the Python client test (not a pyenv one)")

if(NOT DEFINED LIGHTSCOPE_PYTHON_PROTO_DIR)
  # proto/CMakeLists.txt sets it when grpc_python_plugin exists (protobuf-compiler-grpc).
  add_test(NAME server_python_client
           COMMAND sh -c "echo 'server_python_client: no Python stubs: grpc_python_plugin was not found at configure time (Debian package protobuf-compiler-grpc)' >&2; exit 1")
elseif(NOT EXISTS ${LIGHTSCOPE_TEST_PYTHON})
  add_test(NAME server_python_client
           COMMAND sh -c "echo 'server_python_client: ${LIGHTSCOPE_TEST_PYTHON} not found (Debian python3 python3-grpcio python3-protobuf)' >&2; exit 1")
else()
  add_test(NAME server_python_client
           COMMAND ${LIGHTSCOPE_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_client.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(server_python_client PROPERTIES
    ENVIRONMENT "LIGHTSCOPE_SERVER=$<TARGET_FILE:lightscope-server>;LIGHTSCOPE_CLI=$<TARGET_FILE:lightscope>;LIGHTSCOPE_PYTHON_PROTO=${LIGHTSCOPE_PYTHON_PROTO_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
# Two cores: the server and the CLI renders each use every core.
set_tests_properties(server_python_client PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "server;python")
