# Accel: Embree 3 BVH over the scene's shapes and the ray queries built on it.
add_library(lightscope_accel STATIC accel.cpp alpha_coverage.cpp normal_map.cpp)
target_link_libraries(lightscope_accel PUBLIC lightscope_scene PRIVATE embree)
