# OpenCL backend tests: the flat BVH (host only), `--devices` parsing, and with OpenCL the device
# manager, the kernels and their parity with the Embree backend on PoCL's CPU devices.
lightscope_test(flat_bvh_test flat_bvh_test.cpp)
lightscope_test(device_spec_test device_spec_test.cpp)
if(OpenCL_FOUND)
  lightscope_test(opencl_tracer_test opencl_tracer_test.cpp)
  lightscope_test(backend_parity_test backend_parity_test.cpp)
endif()
