# Selection tests: presets, light-path expression parser and automaton, and selection on a traced
# Cornell box.
add_library(lightscope_select_test_paths STATIC hand_paths.cpp)
target_link_libraries(lightscope_select_test_paths PUBLIC lightscope_test_support)

lightscope_test(selection_test selection_test.cpp)
lightscope_test(path_expression_test path_expression_test.cpp)
lightscope_test(cornell_selection_test cornell_selection_test.cpp)
target_link_libraries(selection_test PRIVATE lightscope_select_test_paths)
target_link_libraries(path_expression_test PRIVATE lightscope_select_test_paths)
