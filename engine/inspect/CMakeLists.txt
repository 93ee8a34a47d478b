# Inspect: the tools fed by photon passes; so far light probes, their cube-map storage, the
# spherical plot, light-path clustering, the voxel volume and particle flow.
add_library(lightscope_inspect STATIC cube_map.cpp probe.cpp spherical_plot.cpp light_paths.cpp probe_export.cpp probe_gltf.cpp volume.cpp particles.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_select)
