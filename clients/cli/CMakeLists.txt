# The `lightscope` command-line tool.
add_executable(lightscope main.cpp render_command.cpp camera_options.cpp false_colour_output.cpp demo_scene_command.cpp probe_command.cpp scene_source.cpp selection_options.cpp progress.cpp number_list.cpp text_file.cpp photon_passes.cpp device_option.cpp volume_command.cpp particles_command.cpp)
target_link_libraries(lightscope PRIVATE lightscope_engine lightscope_volume_vdb CLI11::CLI11 spdlog::spdlog)
# The subcommands that talk to a lightscope-server over gRPC. They include generated protobuf
# code, so they must not include OpenImageIO headers (image_io.h), which #undef bswap_32.
target_sources(lightscope PRIVATE remote/remote_connection.cpp remote/remote_format.cpp
  remote/enum_words.cpp
  remote/upload_command.cpp remote/scenes_command.cpp remote/sessions_command.cpp
  remote/tools_commands.cpp remote/watch_command.cpp)
target_include_directories(lightscope PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightscope PRIVATE lightscope_proto)
