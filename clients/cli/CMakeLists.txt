# The `lightscope` command-line tool.
add_executable(lightscope main.cpp render_command.cpp false_colour_output.cpp demo_scene_command.cpp probe_command.cpp scene_source.cpp selection_options.cpp progress.cpp)
target_link_libraries(lightscope PRIVATE lightscope_engine CLI11::CLI11 spdlog::spdlog)
