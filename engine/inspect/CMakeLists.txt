# Inspect: the tools fed by photon passes; so far light probes, their cube-map storage, the
# spherical plot, light-path clustering, the voxel volume and particle flow.
add_library(lightscope_inspect STATIC cube_map.cpp probe.cpp spherical_plot.cpp light_paths.cpp probe_export.cpp probe_gltf.cpp volume.cpp particles.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_select)

# Volume exports (raw + JSON), the ray-marched volume preview and particle-trail drawing; the
# previews use the SPPM camera model.
target_sources(lightscope_inspect PRIVATE volume_frame.cpp volume_export.cpp volume_preview.cpp particle_preview.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_sppm)

# OpenVDB export in a library of its own: only what writes .vdb files links OpenVDB.
add_library(lightscope_volume_vdb STATIC volume_vdb.cpp)
target_link_libraries(lightscope_volume_vdb PUBLIC lightscope_inspect PRIVATE OpenVDB::openvdb)
