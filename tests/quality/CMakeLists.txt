# Contact quality and stability: SAT coherence, pop-through guard, Hunt-Crossley, stability guard,
# passivity controller.
robossis_add_test(test_quality SOURCES test_contact_coherence.cpp test_stability_guard.cpp test_passivity_controller.cpp)
