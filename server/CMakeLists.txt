# The render server: gRPC services over the engine (lightscope_server_core, shared with the
# server tests and the request fuzzer) and the `lightscope-server` executable.
add_library(lightscope_server_core STATIC
  options.cpp auth.cpp auth_interceptor.cpp auth_processor.cpp server_credentials.cpp
  grpc_limits.cpp metrics.cpp call_guard.cpp worker_pool.cpp storage_error.cpp durable_files.cpp
  upload_files.cpp scene_cache.cpp scene_store.cpp convert.cpp bridged_peer.cpp
  session.cpp session_record.cpp session_tools.cpp session_manager.cpp session_restore.cpp
  event_builder.cpp event_cache_key.cpp frame_taper.cpp watch_reactor.cpp
  scene_service.cpp session_service.cpp grpc_web_frames.cpp grpc_web_bridge.cpp
  http_tls.cpp http_connection.cpp static_file_cache.cpp static_files.cpp http_server.cpp server_app.cpp)
target_include_directories(lightscope_server_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lightscope_server_core PUBLIC lightscope_engine lightscope_proto
  gRPC::grpc++_reflection CLI11::CLI11 spdlog::spdlog ZLIB::ZLIB OpenSSL::SSL PkgConfig::httplib)

add_executable(lightscope-server main.cpp)
target_link_libraries(lightscope-server PRIVATE lightscope_server_core)
