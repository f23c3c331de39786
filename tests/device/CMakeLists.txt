# Device capabilities: the Sigma.7's figures and what a device that declares nothing gets from the loop.
robossis_add_test(test_device_capabilities SOURCES test_sigma7_capabilities.cpp test_neutral_capabilities.cpp)
