# The Lightscope engine: one static library per stage of the data flow
# (core -> scene -> accel -> shading -> trace -> device -> select -> inspect, sppm, image), and
# `lightscope_engine` that bundles them.
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(accel)
add_subdirectory(shading)
add_subdirectory(trace)
add_subdirectory(device)
add_subdirectory(select)
add_subdirectory(inspect)
add_subdirectory(image)
add_subdirectory(falsecolour)
add_subdirectory(sppm)
add_subdirectory(session)

add_library(lightscope_engine INTERFACE)
target_link_libraries(lightscope_engine INTERFACE
  lightscope_core lightscope_scene lightscope_accel lightscope_shading lightscope_trace lightscope_device lightscope_select lightscope_inspect lightscope_image lightscope_sppm lightscope_falsecolour lightscope_session)
