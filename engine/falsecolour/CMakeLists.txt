# False colour: colour maps, the value scale (percentile range, log/linear, contour bands),
# false-colour images and their legends (as data and as a colour-bar image).
add_library(lightscope_falsecolour STATIC colour_map.cpp scale.cpp false_colour.cpp)
target_link_libraries(lightscope_falsecolour PUBLIC lightscope_core)
