# Accel: Embree 3 BVH over the scene's shapes and the ray queries built on it, and the flat BVH
# (built by Embree's rtcBuildBVH) that the OpenCL backend uploads.
add_library(lightscope_accel STATIC accel.cpp alpha_coverage.cpp normal_map.cpp flat_bvh.cpp)
target_link_libraries(lightscope_accel PUBLIC lightscope_scene PRIVATE embree)
