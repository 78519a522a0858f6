# Validation cases: validation/<case>/check.cpp becomes validate_<case>.
# CTest runs each with --quick (label "quick"); `make validate` runs the full
# versions and summarize_validation prints results/validation/summary.csv.
add_library(biofsi_validation_harness STATIC harness/summary.cpp)
target_include_directories(biofsi_validation_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(biofsi_validation_harness PUBLIC biofsi_core)
biofsi_use_pch(biofsi_validation_harness)

add_executable(summarize_validation harness/summarize.cpp)
target_link_libraries(summarize_validation PRIVATE biofsi_validation_harness biofsi_deps)
# The pass / fail / info counting of the summary, on hand-written tables (no case runs).
add_test(NAME unit.summarize_validation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/test_summarize.sh $<TARGET_FILE:summarize_validation>)
set_tests_properties(unit.summarize_validation PROPERTIES LABELS unit TIMEOUT 30)

set(BIOFSI_VALIDATION_CASES "" CACHE INTERNAL "")
function(biofsi_validation_case name)
  cmake_parse_arguments(V "" "QUICK_TIMEOUT" "LIBS" ${ARGN})
  add_executable(validate_${name} ${CMAKE_CURRENT_SOURCE_DIR}/check.cpp)
  target_link_libraries(validate_${name} PRIVATE biofsi_validation_harness ${V_LIBS})
  biofsi_use_pch(validate_${name})
  set_target_properties(validate_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/validation)
  if(NOT V_QUICK_TIMEOUT)
    set(V_QUICK_TIMEOUT 300)
  endif()
  add_test(NAME quick.${name}
           COMMAND validate_${name} --quick --out ${PROJECT_BINARY_DIR}/validation-quick
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(quick.${name} PROPERTIES LABELS quick TIMEOUT ${V_QUICK_TIMEOUT})
  set(BIOFSI_VALIDATION_CASES ${BIOFSI_VALIDATION_CASES} ${name} CACHE INTERNAL "")
endfunction()

file(GLOB case_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${case_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    # A case folder still being written (its check.cpp missing) is left out, not an error.
    file(READ ${dir}/CMakeLists.txt listing)
    if(listing MATCHES "biofsi_validation_case" AND NOT EXISTS ${dir}/check.cpp)
      message(STATUS "validation: ${dir} has no check.cpp yet: skipped")
    else()
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
