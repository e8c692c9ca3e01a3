target_sources(episervo_control PRIVATE references.cpp decoupling.cpp laws.cpp epipolar_smc_task.cpp depth_correction.cpp epipolar_smc_params.cpp law_in_force.cpp epipolar_smc_controller.cpp)
