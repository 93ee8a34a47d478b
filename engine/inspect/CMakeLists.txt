# Inspect: the tools fed by photon passes; so far light probes, their cube-map storage, the
# spherical plot, light-path clustering and the voxel volume.
add_library(lightscope_inspect STATIC cube_map.cpp probe.cpp spherical_plot.cpp light_paths.cpp probe_export.cpp probe_gltf.cpp volume.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_select)
