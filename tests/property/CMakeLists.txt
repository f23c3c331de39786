# Property tests: every public entry point on generated hostile input (finite, huge, tiny, NaN, Inf, out of
# limits). ROBOSSIS_PROPERTY_CASES sets the cases per entry point (scripts/fuzz runs a long one).
robossis_add_test(test_property SOURCES test_property.cpp)
