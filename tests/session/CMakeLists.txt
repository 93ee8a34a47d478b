# Live sessions: scene edits, tools fed by passes, camera changes.
lightscope_test(live_session_test live_session_test.cpp)
lightscope_test(environment_session_test environment_session_test.cpp)
