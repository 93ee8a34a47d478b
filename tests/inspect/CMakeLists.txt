# Inspection tool tests: light probes, spherical plots, light paths.
lightscope_test(probe_test probe_test.cpp)
lightscope_test(light_paths_test light_paths_test.cpp)
