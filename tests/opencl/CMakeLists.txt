# OpenCL backend tests: the flat BVH (host only), the device manager and the kernels on PoCL.
lightscope_test(flat_bvh_test flat_bvh_test.cpp)
lightscope_test(device_spec_test device_spec_test.cpp)
if(OpenCL_FOUND)
  lightscope_test(opencl_tracer_test opencl_tracer_test.cpp)
endif()
