# Teleoperation: mapper, simulated sigma.7, joint drives, haptic loop, recorder, runner.
robossis_add_test(test_teleop SOURCES test_mapper.cpp test_simulated_sigma7.cpp test_joint_drive.cpp test_haptic_loop.cpp
                  test_haptic_loop_quality.cpp test_haptic_loop_safety.cpp)
# Its own executable: a counting global operator new.
robossis_add_test(test_teleop_noalloc SOURCES test_teleop_noalloc.cpp)
find_package(Threads REQUIRED)
robossis_add_test(test_loop_runner SOURCES test_loop_runner.cpp LIBS Threads::Threads)
# Finite input never gives non-finite output with a success status (scripts, mapper).
robossis_add_test(test_teleop_finite SOURCES test_teleop_finite.cpp)
