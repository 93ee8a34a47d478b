# Inspect: the tools fed by photon passes; so far light probes, their cube-map storage and the
# spherical plot.
add_library(lightscope_inspect STATIC cube_map.cpp probe.cpp spherical_plot.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_select)
