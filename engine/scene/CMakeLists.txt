# Scene: in-memory scene types, glTF loading, programmatic glTF building, the built-in demo scenes.
add_library(lightscope_scene STATIC
  scene.cpp
  environment.cpp
  scene_environment.cpp
  gltf_builder.cpp
  demo_scenes.cpp
  texture.cpp
  tangents.cpp
  gltf_loader.cpp
  gltf_parse.cpp
  gltf_diagnostics.cpp
  gltf_values.cpp
  gltf_accessor.cpp
  gltf_transform.cpp
  gltf_mesh.cpp
  gltf_instancing.cpp
  gltf_material.cpp
  gltf_texture_ref.cpp
  gltf_image.cpp
  gltf_lights.cpp
  gltf_camera.cpp)
target_link_libraries(lightscope_scene PUBLIC lightscope_core PRIVATE TinyGLTF::TinyGLTF spdlog::spdlog)
