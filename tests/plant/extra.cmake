# the MuJoCo plant's tests load the MJCF `fuzzyforce mjcf` writes with MuJoCo itself
target_link_libraries(test_plant PRIVATE mujoco::mujoco)
