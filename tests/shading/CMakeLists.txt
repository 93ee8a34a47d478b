# Shading tests: BSDF lobes and Fresnel; closed forms of whole scenes for the material model
# (thin walls, refracted radiance, shading normals, material extensions, volume attenuation).
lightscope_test(bsdf_test bsdf_test.cpp)
lightscope_test(thin_glass_test thin_glass_test.cpp)
lightscope_test(refracted_radiance_test refracted_radiance_test.cpp)
lightscope_test(shading_normal_furnace_test shading_normal_furnace_test.cpp)
lightscope_test(material_extensions_test material_extensions_test.cpp)
lightscope_test(volume_attenuation_test volume_attenuation_test.cpp)
