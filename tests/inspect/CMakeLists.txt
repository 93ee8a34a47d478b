# Inspection tool tests: light probes, spherical plots, light paths, volumes, particles.
lightscope_test(probe_test probe_test.cpp)
lightscope_test(light_paths_test light_paths_test.cpp)
lightscope_test(volume_test volume_test.cpp)
lightscope_test(particles_test particles_test.cpp)
