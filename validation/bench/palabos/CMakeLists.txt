# biofsi_bench_palabos: the Palabos 1.5 reference (Debian libplb-dev).
# A missing piece is reported and the target skipped, so `make bench` still
# measures biofsi; run.sh says that the Palabos rows are missing.
#
# Debian's PalabosConfig.cmake calls find_package(TinyXML REQUIRED), for which
# no Find module is installed, so it cannot be used; the three pieces are found
# directly. libplb.so links libmpi: it was built with PLB_MPI_PARALLEL, and the
# headers must see the same definition (it changes class layouts, e.g. PlbTimer).
find_path(PALABOS_INCLUDE_DIR palabos3D.h PATH_SUFFIXES palabos)
find_library(PALABOS_LIBRARY plb)
find_library(TINYXML_LIBRARY tinyxml)
find_package(MPI COMPONENTS CXX QUIET)

set(missing "")
if(NOT PALABOS_INCLUDE_DIR OR NOT PALABOS_LIBRARY)
  list(APPEND missing "Palabos (Debian package libplb-dev)")
endif()
if(NOT TINYXML_LIBRARY)
  list(APPEND missing "TinyXML (libtinyxml-dev)")
endif()
if(NOT MPI_CXX_FOUND)
  list(APPEND missing "MPI (libopenmpi-dev openmpi-bin)")
endif()
if(missing)
  message(WARNING "biofsi: BIOFSI_WITH_PALABOS_BENCH is ON but ${missing} not found: "
                  "biofsi_bench_palabos is not built (run 'make deps' via 'make bench').")
  return()
endif()

add_executable(biofsi_bench_palabos benchmark.cpp)
# SYSTEM: Palabos 1.5 is C++98 code (std::auto_ptr, ...) whose warnings are not ours.
target_include_directories(biofsi_bench_palabos SYSTEM PRIVATE ${PALABOS_INCLUDE_DIR})
target_compile_definitions(biofsi_bench_palabos PRIVATE PLB_MPI_PARALLEL PLB_USE_POSIX)
target_link_libraries(biofsi_bench_palabos PRIVATE ${PALABOS_LIBRARY} ${TINYXML_LIBRARY}
                                                   MPI::MPI_CXX Eigen3::Eigen
                                                   Boost::program_options)

# The accuracy-cost benchmark's Palabos side (accuracy.cpp): the same problems as
# biofsi_bench_accuracy; includes the duct series (validation/square_duct/duct_exact.hpp).
add_executable(biofsi_bench_palabos_accuracy accuracy.cpp)
target_include_directories(biofsi_bench_palabos_accuracy SYSTEM PRIVATE ${PALABOS_INCLUDE_DIR})
target_include_directories(biofsi_bench_palabos_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/validation/square_duct
                                                                ${PROJECT_SOURCE_DIR}/validation/bench)
target_compile_definitions(biofsi_bench_palabos_accuracy PRIVATE PLB_MPI_PARALLEL PLB_USE_POSIX)
target_link_libraries(biofsi_bench_palabos_accuracy PRIVATE ${PALABOS_LIBRARY} ${TINYXML_LIBRARY}
                                                            MPI::MPI_CXX Eigen3::Eigen)
