# Trace: enriched photon paths, SegmentBatch, light sampling, and the tracer backends
# (embree/ = CPU; opencl/ = OpenCL devices, built when an OpenCL driver and headers are found).
add_library(lightscope_trace STATIC light_sampler.cpp environment_light.cpp photon_escape.cpp
  embree/cpu_photon_tracer.cpp)
target_link_libraries(lightscope_trace PUBLIC lightscope_shading lightscope_core)
if(OpenCL_FOUND)
  add_subdirectory(opencl)
endif()
