# libFuzzer targets, built only with clang. gltf_loader_fuzz feeds arbitrary bytes to
# loadGltfMemory; the scene sources are compiled a second time with coverage instrumentation and
# ASan/UBSan (lightscope_scene_fuzz) so that the fuzzer sees inside the loader in any clang build.
# scripts/fuzz-loader.sh builds and runs it.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

  get_target_property(scene_dir lightscope_scene SOURCE_DIR)
  get_target_property(scene_sources lightscope_scene SOURCES)
  get_target_property(scene_links lightscope_scene LINK_LIBRARIES)
  list(TRANSFORM scene_sources PREPEND ${scene_dir}/)
  add_library(lightscope_scene_fuzz STATIC ${scene_sources})
  target_compile_options(lightscope_scene_fuzz PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
  target_link_libraries(lightscope_scene_fuzz PUBLIC ${scene_links})

  add_executable(gltf_loader_fuzz gltf_loader_fuzz.cpp)
  target_compile_options(gltf_loader_fuzz PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_options(gltf_loader_fuzz PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_libraries(gltf_loader_fuzz PRIVATE lightscope_scene_fuzz)
endif()

# request_fuzz: the server's request validation and conversion (a second, instrumented copy of
# all its sources and of the live session's, so that a new source file needs no change here) fed
# with arbitrary protobuf messages. scripts/fuzz-requests.sh runs it.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_target_property(server_dir lightscope_server_core SOURCE_DIR)
  get_target_property(server_sources lightscope_server_core SOURCES)
  get_target_property(server_links lightscope_server_core LINK_LIBRARIES)
  list(TRANSFORM server_sources PREPEND ${server_dir}/)
  get_target_property(session_dir lightscope_session SOURCE_DIR)
  get_target_property(session_sources lightscope_session SOURCES)
  list(TRANSFORM session_sources PREPEND ${session_dir}/)
  add_library(lightscope_request_fuzz STATIC ${server_sources} ${session_sources})
  target_compile_options(lightscope_request_fuzz PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
  target_include_directories(lightscope_request_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(lightscope_request_fuzz PUBLIC ${server_links})

  add_executable(request_fuzz request_fuzz.cpp)
  target_compile_options(request_fuzz PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_options(request_fuzz PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_libraries(request_fuzz PRIVATE lightscope_request_fuzz)
endif()
