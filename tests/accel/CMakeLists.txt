# Accel tests: ray queries and hit data.
lightscope_test(accel_test accel_test.cpp)
