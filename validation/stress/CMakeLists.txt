# `make stress`: the stability map of the lattice Boltzmann
# fluid over tau, Mach number and collision model on a forced channel and a
# decaying shear wave. A measurement, not a pass/fail case, so no CTest test
# here: `biofsi_stress --quick` is the < 60 s subset CI may run.
add_executable(biofsi_stress stress.cpp sweep.cpp flows.cpp monitor.cpp report.cpp)
target_link_libraries(biofsi_stress PRIVATE biofsi_flow biofsi_io)
set_target_properties(biofsi_stress PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               ${PROJECT_BINARY_DIR}/validation/stress)

# The coupled cilium's stability region: K_s, K_b, rho_d, tau.
add_executable(biofsi_filament_stress filament_stress.cpp)
target_link_libraries(biofsi_filament_stress PRIVATE biofsi_cilium)
set_target_properties(biofsi_filament_stress PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                        ${PROJECT_BINARY_DIR}/validation/stress)
