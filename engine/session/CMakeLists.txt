#Session : a live scene with its photon passes, image and tools, edited while it renders.
add_library(lightscope_session STATIC live_session.cpp memory_estimate.cpp environment_setting.cpp)
target_link_libraries(lightscope_session PUBLIC lightscope_sppm lightscope_inspect)
target_link_libraries(lightscope_session PRIVATE spdlog::spdlog)
