# Inspect: the tools fed by photon passes; so far light probes, their cube-map storage, the
# spherical plot, light-path clustering, the voxel volume and particle flow.
add_library(lightscope_inspect STATIC cube_map.cpp probe.cpp spherical_plot.cpp light_paths.cpp probe_export.cpp probe_gltf.cpp volume.cpp particles.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_select)

# Volume exports (raw + JSON), the ray-marched volume preview and particle-trail drawing; the
# previews use the SPPM camera model.
target_sources(lightscope_inspect PRIVATE volume_frame.cpp volume_export.cpp volume_preview.cpp particle_preview.cpp)
target_link_libraries(lightscope_inspect PUBLIC lightscope_sppm)

# OpenVDB export: OpenVDB is in a module of its own (lightscope_volume_vdb_files), loaded when the
# first .vdb file is written, so nothing else loads it.
add_library(lightscope_volume_vdb_files MODULE volume_vdb_module.cpp)
target_include_directories(lightscope_volume_vdb_files PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(lightscope_volume_vdb_files PRIVATE OpenVDB::openvdb)
# (Default symbol visibility: the grid templates' static members it instantiates must resolve to
# libopenvdb's own, or openvdb::initialize() crashes.)
add_library(lightscope_volume_vdb STATIC volume_vdb.cpp)
target_link_libraries(lightscope_volume_vdb PUBLIC lightscope_inspect)
target_compile_definitions(lightscope_volume_vdb
  PRIVATE LIGHTSCOPE_VOLUME_VDB_MODULE="$<TARGET_FILE:lightscope_volume_vdb_files>")
add_dependencies(lightscope_volume_vdb lightscope_volume_vdb_files)
