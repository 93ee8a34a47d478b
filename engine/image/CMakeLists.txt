# Image: the linear float image type, tone mapping, and image files and encodings. OpenImageIO is
# in a module of its own (lightscope_image_files), loaded on first use, so programs that never
# touch an image file (the CLI's --help and remote commands) do not load its ~250 libraries.
add_library(lightscope_image_files MODULE image_files_module.cpp)
target_include_directories(lightscope_image_files PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(lightscope_image_files PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(lightscope_image_files PROPERTIES CXX_VISIBILITY_PRESET hidden)

add_library(lightscope_image STATIC image_io.cpp image_codec.cpp)
target_link_libraries(lightscope_image PUBLIC lightscope_core PRIVATE Imath::Imath)
target_compile_definitions(lightscope_image
  PRIVATE LIGHTSCOPE_IMAGE_FILES_MODULE="$<TARGET_FILE:lightscope_image_files>")
# Whatever links the image library finds the module built.
add_dependencies(lightscope_image lightscope_image_files)
