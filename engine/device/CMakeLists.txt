# Device: what `--devices` names, the OpenCL devices of the machine and their compiled programs,
# and the choice of photon tracer backend (Embree, or OpenCL with a fall back to Embree).
add_library(lightscope_device STATIC device_spec.cpp tracer_backend.cpp)
target_link_libraries(lightscope_device PUBLIC lightscope_trace PRIVATE spdlog::spdlog)
if(OpenCL_FOUND)
  add_library(lightscope_opencl_runtime STATIC opencl_devices.cpp program_cache.cpp)
  target_link_libraries(lightscope_opencl_runtime PUBLIC OpenCL::OpenCL lightscope_core)
  target_link_libraries(lightscope_device PUBLIC lightscope_trace_opencl)
  target_compile_definitions(lightscope_device PUBLIC LIGHTSCOPE_HAVE_OPENCL=1)
endif()
