# Core utility tests.
lightscope_test(core_test core_test.cpp)
