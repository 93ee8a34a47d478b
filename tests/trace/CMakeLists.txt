# Photon tracer tests: closed forms, energy, caustics, enriched state, determinism.
lightscope_test(point_light_irradiance_test point_light_irradiance_test.cpp)
lightscope_test(energy_test energy_test.cpp)
lightscope_test(caustic_test caustic_test.cpp)
lightscope_test(determinism_test determinism_test.cpp)
lightscope_test(light_sampler_test light_sampler_test.cpp)
lightscope_test(enriched_state_test enriched_state_test.cpp)
lightscope_test(environment_light_test environment_light_test.cpp)
lightscope_test(escape_test escape_test.cpp)
