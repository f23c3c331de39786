robossis_add_test(test_core SOURCES test_rotation.cpp test_pose.cpp test_tolerances.cpp)
robossis_add_test(test_core_finite SOURCES test_core_finite.cpp)
