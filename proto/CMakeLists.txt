# The public API (lightscope.v1): C++ messages and gRPC stubs generated at build time, and the
# Python modules for the Python client (protoc --python_out with Debian's grpc_python_plugin).
find_program(PROTOC protoc REQUIRED)
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
find_program(GRPC_PYTHON_PLUGIN grpc_python_plugin)

set(proto_names common scenes sessions events)
set(proto_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${out_dir})
set(proto_sources "")
set(proto_headers "")
set(proto_files "")
foreach(name IN LISTS proto_names)
  set(file ${proto_dir}/lightscope/v1/${name}.proto)
  list(APPEND proto_files ${file})
  set(base ${out_dir}/lightscope/v1/${name})
  list(APPEND proto_sources ${base}.pb.cc ${base}.grpc.pb.cc)
  list(APPEND proto_headers ${base}.pb.h ${base}.grpc.pb.h)
endforeach()
# The headers are outputs too: without them, ninja does not know that a compile which includes
# one must wait for protoc, and an incremental build after a .proto edit compiles stale code.
add_custom_command(
  OUTPUT ${proto_sources} ${proto_headers}
  COMMAND ${PROTOC} -I${proto_dir} --cpp_out=${out_dir} --grpc_out=${out_dir}
          --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN} ${proto_files}
  DEPENDS ${proto_files}
  COMMENT "Generating C++ for proto/lightscope/v1")

add_library(lightscope_proto STATIC ${proto_sources})
# Generated code is not ours to keep warning-free.
target_compile_options(lightscope_proto PRIVATE -w)
target_include_directories(lightscope_proto SYSTEM PUBLIC ${out_dir})
target_link_libraries(lightscope_proto PUBLIC gRPC::grpc++ protobuf::libprotobuf)

if(GRPC_PYTHON_PLUGIN)
  set(python_dir ${CMAKE_CURRENT_BINARY_DIR}/python)
  set(python_outputs "")
  foreach(name IN LISTS proto_names)
    list(APPEND python_outputs ${python_dir}/lightscope/v1/${name}_pb2.py
                               ${python_dir}/lightscope/v1/${name}_pb2_grpc.py)
  endforeach()
  add_custom_command(
    OUTPUT ${python_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${python_dir}
    COMMAND ${PROTOC} -I${proto_dir} --python_out=${python_dir} --grpc_out=${python_dir}
            --plugin=protoc-gen-grpc=${GRPC_PYTHON_PLUGIN} ${proto_files}
    DEPENDS ${proto_files}
    COMMENT "Generating Python for proto/lightscope/v1")
  add_custom_target(lightscope_proto_python ALL DEPENDS ${python_outputs})
  set(LIGHTSCOPE_PYTHON_PROTO_DIR ${python_dir} PARENT_SCOPE)
endif()
