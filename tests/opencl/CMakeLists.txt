# OpenCL backend tests: the flat BVH (host only), the device manager and the kernels on PoCL.
lightscope_test(flat_bvh_test flat_bvh_test.cpp)
