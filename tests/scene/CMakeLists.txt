# Scene tests: the glTF loader (documents built in the test with test_gltf.h, plus the shared
# scenes when LIGHTSCOPE_SHARED_SCENES names their folder), texture sampling, texture maps
# (coordinates, transforms, tangents), and alpha modes and normal maps on traced paths.
lightscope_test(gltf_loader_test gltf_loader_test.cpp)
lightscope_test(texture_test texture_test.cpp)
lightscope_test(gltf_texture_maps_test gltf_texture_maps_test.cpp)
lightscope_test(alpha_mode_test alpha_mode_test.cpp)
lightscope_test(normal_map_test normal_map_test.cpp)
lightscope_test(conformance_models_test conformance_models_test.cpp)
