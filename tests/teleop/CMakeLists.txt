# Teleoperation: mapper and simulated sigma.7.
robossis_add_test(test_teleop SOURCES test_mapper.cpp test_simulated_sigma7.cpp)
# Finite input never gives non-finite output with a success status (scripts, mapper).
robossis_add_test(test_teleop_finite SOURCES test_teleop_finite.cpp)
# The replay reader on malformed CSV cells (buttons masks, trailing garbage, empty optional cells).
robossis_add_test(test_csv_replay SOURCES test_csv_replay.cpp LIBS GTest::gmock)
