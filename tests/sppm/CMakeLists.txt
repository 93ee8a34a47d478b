# SPPM tests: white furnace and point-light illuminance closed forms, convergence, the photon grid,
# the vectorised gather.
lightscope_test(furnace_test furnace_test.cpp)
lightscope_test(convergence_test convergence_test.cpp)
lightscope_test(photon_grid_test photon_grid_test.cpp)
lightscope_test(illuminance_test illuminance_test.cpp)
lightscope_test(gather_test gather_test.cpp)
lightscope_test(environment_render_test environment_render_test.cpp)
