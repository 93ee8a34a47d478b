# Image: the linear float image type and EXR/PNG output through OpenImageIO.
add_library(lightscope_image STATIC image_io.cpp image_codec.cpp)
target_link_libraries(lightscope_image PUBLIC lightscope_core PRIVATE OpenImageIO::OpenImageIO)
