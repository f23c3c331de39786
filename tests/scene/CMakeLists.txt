# Scene: the robot with its bones, the default scene and the scene loader.
robossis_add_test(test_scene SOURCES test_scene.cpp test_load_robossis_scene.cpp LIBS robossis::urdf)
