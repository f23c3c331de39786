robossis_add_test(test_core SOURCES test_rotation.cpp test_pose.cpp)
