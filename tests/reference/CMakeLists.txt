# Owns the ctest registration of the Cycles reference test (compare.py, label "reference"): the
# built CLI renders each scene of scenes.py and is compared with the committed Cycles EXRs. It
# runs LIGHTSCOPE_TEST_PYTHON (tests/server/python), which needs numpy (Debian python3-numpy).
add_test(NAME reference_cycles
         COMMAND ${LIGHTSCOPE_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare.py
                 --lightscope $<TARGET_FILE:lightscope> --out ${CMAKE_CURRENT_BINARY_DIR}/renders)
# Two cores: each render runs two threads; about a minute in all.
set_tests_properties(reference_cycles PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS reference
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
