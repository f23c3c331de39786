# Teleoperation: mapper, simulated sigma.7, joint drives, haptic loop, recorder, runner.
robossis_add_test(test_teleop SOURCES test_mapper.cpp test_simulated_sigma7.cpp test_joint_drive.cpp test_haptic_loop.cpp
                  test_haptic_loop_quality.cpp test_haptic_loop_safety.cpp)
# Its own executable: it replaces operator new and the malloc family to count heap calls.
robossis_add_test(test_teleop_noalloc SOURCES test_teleop_noalloc.cpp)
find_package(Threads REQUIRED)
robossis_add_test(test_loop_runner SOURCES test_loop_runner.cpp LIBS Threads::Threads)
# SessionRecorder's tracking error and device deviation (Fig. 5C) against closed forms.
robossis_add_test(test_session_recorder SOURCES test_session_recorder.cpp)
# Bad input to the loop, its drives and its runner (capabilities, device clock and sequence, dt, joint
# limits, runner exclusivity and stop, latency overflow).
robossis_add_test(test_loop_hardening SOURCES test_loop_hardening.cpp LIBS Threads::Threads)
# Finite input never gives non-finite output with a success status (scripts, mapper).
robossis_add_test(test_teleop_finite SOURCES test_teleop_finite.cpp)
# The replay reader on malformed CSV cells (buttons masks, trailing garbage, empty optional cells).
robossis_add_test(test_csv_replay SOURCES test_csv_replay.cpp LIBS GTest::gmock)
