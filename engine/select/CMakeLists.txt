# Select: which photon segments a tool reads: presets and compiled light-path expressions.
add_library(lightscope_select STATIC selection.cpp path_expression.cpp)
target_link_libraries(lightscope_select PUBLIC lightscope_trace)
