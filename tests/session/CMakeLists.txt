# Above the loop: the fixed-rate runner and the session recorder.
find_package(Threads REQUIRED)
robossis_add_test(test_loop_runner SOURCES test_loop_runner.cpp LIBS Threads::Threads)
# SessionRecorder's tracking error and device deviation (Fig. 5C) against closed forms.
robossis_add_test(test_session_recorder SOURCES test_session_recorder.cpp)
# Bad input to the runner (rates beyond the loop's dt range, exclusivity, stop, latency overflow).
robossis_add_test(test_session_hardening SOURCES test_session_hardening.cpp LIBS Threads::Threads)
