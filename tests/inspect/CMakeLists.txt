# Inspection tool tests: light probes.
lightscope_test(probe_test probe_test.cpp)
