# Device: what `--devices` names (lightscope_device_spec, no OpenCL needed), the OpenCL devices of
# the machine and their compiled programs (lightscope_opencl_runtime), and the choice of photon
# tracer backend (lightscope_device: Embree, or OpenCL with a fall back to Embree).
add_library(lightscope_device_spec STATIC device_spec.cpp)
target_link_libraries(lightscope_device_spec PUBLIC lightscope_core)
add_library(lightscope_device STATIC tracer_backend.cpp)
target_link_libraries(lightscope_device PUBLIC lightscope_trace lightscope_device_spec
  PRIVATE spdlog::spdlog)
if(OpenCL_FOUND)
  add_library(lightscope_opencl_runtime STATIC opencl_devices.cpp program_cache.cpp)
  target_link_libraries(lightscope_opencl_runtime PUBLIC OpenCL::OpenCL lightscope_device_spec)
  target_link_libraries(lightscope_device PUBLIC lightscope_trace_opencl)
  target_compile_definitions(lightscope_device PUBLIC LIGHTSCOPE_HAVE_OPENCL=1)
endif()
