# `make bench`: biofsi's lattice Boltzmann kernels against a
# memory-bandwidth roofline and against Palabos 1.5. The programs measure and have no CTest
# tests (one unit test checks the accuracy-cost tables' logic, below); validation/bench/run.sh
# runs them all and reports.

# STREAM-style copy/triad bandwidth: the roofline every MLUPS figure is divided by.
add_executable(biofsi_bench_stream stream.cpp)
target_link_libraries(biofsi_bench_stream PRIVATE biofsi_deps)
# GCC would turn the copy loop into a memcpy call, and glibc's memcpy switches to
# non-temporal stores for large copies; an LBM kernel's loop uses ordinary stores,
# so the roofline must be measured with ordinary stores too.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(biofsi_bench_stream PRIVATE -fno-tree-loop-distribute-patterns)
endif()

# The biofsi kernel benchmark (lbm.cpp).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lbm.cpp)
  add_executable(biofsi_bench_lbm lbm.cpp)
  target_link_libraries(biofsi_bench_lbm PRIVATE biofsi_flow)
endif()

# The Palabos reference: only with -DBIOFSI_WITH_PALABOS_BENCH=ON (make bench),
# so the normal build needs neither Palabos nor MPI.
if(BIOFSI_WITH_PALABOS_BENCH)
  add_subdirectory(palabos)
endif()

# The whole coupled cilium step against its kernel-only rate (cilium_step.cpp).
add_executable(biofsi_bench_cilium_step cilium_step.cpp)
target_link_libraries(biofsi_bench_cilium_step PRIVATE biofsi_cilium)

# The accuracy-cost benchmark, biofsi's side (accuracy.cpp; the Palabos side is
# palabos/accuracy.cpp): reuses the validation cases' setups.
add_executable(biofsi_bench_accuracy accuracy.cpp)
target_include_directories(biofsi_bench_accuracy PRIVATE
  ${PROJECT_SOURCE_DIR}/validation/poiseuille ${PROJECT_SOURCE_DIR}/validation/square_duct
  ${PROJECT_SOURCE_DIR}/validation/womersley)
target_link_libraries(biofsi_bench_accuracy PRIVATE biofsi_cilium biofsi_validation_harness)

# The front, best-point, ratio and order logic of its figures and tables, on hand-made points.
add_test(NAME unit.accuracy_cost
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/paper-figures/test_accuracy_cost.py)
set_tests_properties(unit.accuracy_cost PROPERTIES LABELS unit TIMEOUT 60)

# The whole chapter 6 step at the quick profile's size (ctc_step.cpp).
add_executable(biofsi_bench_ctc_step ctc_step.cpp)
target_link_libraries(biofsi_bench_ctc_step PRIVATE biofsi_ctc)
