# Inspection tool tests: light probes, spherical plots, light paths, volumes, particles.
lightscope_test(probe_test probe_test.cpp)
lightscope_test(light_paths_test light_paths_test.cpp)
lightscope_test(volume_test volume_test.cpp)
lightscope_test(particles_test particles_test.cpp)
lightscope_test(volume_export_test volume_export_test.cpp)
target_link_libraries(volume_export_test PRIVATE lightscope_volume_vdb OpenVDB::openvdb)
lightscope_test(volume_preview_test volume_preview_test.cpp)
lightscope_test(particle_preview_test particle_preview_test.cpp)
