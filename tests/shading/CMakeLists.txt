# Shading tests: BSDF lobes and Fresnel.
lightscope_test(bsdf_test bsdf_test.cpp)
