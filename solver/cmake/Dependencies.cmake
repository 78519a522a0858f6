# Every dependency comes from a Debian 12 package; a missing one stops the
# configure step with the name of the package that provides it (make deps).
macro(biofsi_require found package what)
  if(NOT ${found})
    message(FATAL_ERROR "biofsi: ${what} not found. Install the Debian package '${package}' "
                        "(or run 'make deps').")
  endif()
endmacro()

find_package(Eigen3 3.3 NO_MODULE QUIET)
biofsi_require(Eigen3_FOUND libeigen3-dev "Eigen3")
find_package(GSL QUIET)
biofsi_require(GSL_FOUND libgsl-dev "GSL")
find_package(Boost 1.74 QUIET COMPONENTS program_options)
biofsi_require(Boost_FOUND "libboost-program-options-dev" "Boost.Program_options")
find_path(BOOST_MATH_INCLUDE boost/math/special_functions/bessel.hpp HINTS ${Boost_INCLUDE_DIRS})
biofsi_require(BOOST_MATH_INCLUDE libboost-math-dev "Boost.Math")
find_package(OpenMP QUIET)
biofsi_require(OpenMP_CXX_FOUND "g++ (libgomp)" "OpenMP")
find_package(GTest QUIET)
biofsi_require(GTest_FOUND libgtest-dev "GoogleTest")
find_path(FCCP_INCLUDE_DIR libfccp/csv.h)
biofsi_require(FCCP_INCLUDE_DIR libfccp-dev "fast-cpp-csv-parser")
find_package(fmt 9 QUIET)
biofsi_require(fmt_FOUND libfmt-dev "fmt")
find_package(Threads REQUIRED)

add_library(biofsi_deps INTERFACE)
target_link_libraries(biofsi_deps INTERFACE Eigen3::Eigen GSL::gsl Boost::program_options
                                            OpenMP::OpenMP_CXX fmt::fmt Threads::Threads)
target_include_directories(biofsi_deps SYSTEM INTERFACE ${FCCP_INCLUDE_DIR} ${BOOST_MATH_INCLUDE})
