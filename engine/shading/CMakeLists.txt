#Shading : material parameters at a surface point, BSDF lobes and their sampling.
add_library(
    lightscope_shading STATIC material_eval.cpp fresnel.cpp microfacet.cpp layers.cpp bsdf.cpp)
    target_link_libraries(lightscope_shading PUBLIC lightscope_accel)
