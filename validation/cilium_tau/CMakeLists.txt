biofsi_validation_case(cilium_tau LIBS biofsi_cilium QUICK_TIMEOUT 600)
target_include_directories(validate_cilium_tau PRIVATE ${PROJECT_SOURCE_DIR}/validation/cilium_grid
                                                       ${PROJECT_SOURCE_DIR}/validation/womersley)
