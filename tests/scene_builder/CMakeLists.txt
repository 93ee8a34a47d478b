# Tests of the glTF builder, the Cornell demo scene and the generated test scenes (parsed back with
# tinygltf, and with the engine's loader).
lightscope_test(gltf_builder_test gltf_builder_test.cpp)
target_link_libraries(gltf_builder_test PRIVATE TinyGLTF::TinyGLTF)
