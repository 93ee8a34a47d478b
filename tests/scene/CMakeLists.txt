# Scene tests: the glTF loader (documents built in the test, plus the shared scenes when
# LIGHTSCOPE_SHARED_SCENES names their folder) and texture sampling.
lightscope_test(gltf_loader_test gltf_loader_test.cpp)
lightscope_test(texture_test texture_test.cpp)
