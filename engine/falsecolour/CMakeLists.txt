# False colour: colour maps, the value scale (percentile range, log/linear, contour bands),
# false-colour images and their legends (as data, as a colour-bar image, and labelled with their
# values through the image module's text rendering).
add_library(lightscope_falsecolour STATIC colour_map.cpp scale.cpp false_colour.cpp legend_image.cpp)
target_link_libraries(lightscope_falsecolour PUBLIC lightscope_core PRIVATE lightscope_image)
