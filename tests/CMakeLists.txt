# Unit tests mirror solver/: tests/<area>/*.cpp become the executable
# biofsi_tests_<area>, discovered by CTest with the label "unit".
include(GoogleTest)
function(biofsi_unit_tests area)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(sources)
    add_executable(biofsi_tests_${area} ${sources})
    target_link_libraries(biofsi_tests_${area} PRIVATE biofsi_${area} GTest::gtest_main ${ARGN})
    biofsi_use_pch(biofsi_tests_${area})
    gtest_discover_tests(biofsi_tests_${area} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(area core lattice units io lbm boundary flow analysis structure ibm cilium geometry dpd membrane adhesion ctc)
  biofsi_unit_tests(${area})
endforeach()
add_subdirectory(app)

# The report scripts' own tests (paper-figures/), run with Debian's python3 (numpy, matplotlib).
find_program(BIOFSI_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BIOFSI_SYSTEM_PYTHON)
  file(GLOB figure_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures/test_*.py)
  foreach(test_file ${figure_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME paper_figures.${name} COMMAND ${BIOFSI_SYSTEM_PYTHON} ${test_file})
    set_tests_properties(paper_figures.${name} PROPERTIES LABELS unit TIMEOUT 120)
  endforeach()
endif()

# The library's CMake dependencies equal its includes, without cycles (tests/architecture).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME architecture.dependencies
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_dependencies.py
                   ${PROJECT_SOURCE_DIR}/solver)
  set_tests_properties(architecture.dependencies PROPERTIES LABELS unit TIMEOUT 60)
endif()

# Every C++ file keeps the style of .clang-format (tests/architecture/check_format.sh).
add_test(NAME architecture.format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.format PROPERTIES LABELS unit TIMEOUT 120)
