# False-colour tests: colour maps (endpoints, lightness), the scale, legends and contour bands.
lightscope_test(colour_map_test colour_map_test.cpp)
lightscope_test(false_colour_test false_colour_test.cpp)
lightscope_test(legend_image_test legend_image_test.cpp)
