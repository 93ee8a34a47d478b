# SPPM tests: the white furnace closed form and convergence of the demo scene.
lightscope_test(furnace_test furnace_test.cpp)
lightscope_test(convergence_test convergence_test.cpp)
lightscope_test(photon_grid_test photon_grid_test.cpp)
