# Contact quality: SAT coherence, pop-through guard, Hunt-Crossley.
robossis_add_test(test_quality SOURCES test_contact_coherence.cpp)
