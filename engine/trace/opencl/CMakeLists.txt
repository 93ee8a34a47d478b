# OpenCL backend: the packed device scene, the kernels (kernels/*.cl, embedded into the library
# as one source string at build time; editing a .cl file re-runs this step) and the tracer.
set(kernel_files types.cl philox.cl geometry.cl bsdf.cl emission.cl trace.cl)
set(kernel_source "")
foreach(file IN LISTS kernel_files)
  set(path ${CMAKE_CURRENT_SOURCE_DIR}/kernels/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} text)
  string(APPEND kernel_source "// ---- ${file}\n${text}\n")
endforeach()
configure_file(kernel_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/kernel_source.cpp @ONLY)

add_library(lightscope_trace_opencl STATIC device_scene.cpp opencl_photon_tracer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/kernel_source.cpp)
target_link_libraries(lightscope_trace_opencl PUBLIC lightscope_trace lightscope_opencl_runtime)
