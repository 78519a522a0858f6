# The library: one target per concept folder, so each builds and is tested
# on its own. A folder with only headers becomes an INTERFACE target. Each DEPENDS list is
# exactly the folders the area's files include (tests/architecture checks it).
# One precompiled header for every target: the heavy headers (Eigen with -march=native, fmt,
# the standard library) are parsed once per build instead of once per file.
add_library(biofsi_pch OBJECT cmake/precompiled.cpp)
target_link_libraries(biofsi_pch PRIVATE biofsi_deps)
target_precompile_headers(biofsi_pch PRIVATE cmake/precompiled.hpp)
function(biofsi_use_pch target)
  target_precompile_headers(${target} REUSE_FROM biofsi_pch)
endfunction()

function(biofsi_area name)
  cmake_parse_arguments(A "" "" "DEPENDS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(biofsi_${name} STATIC ${sources})
    target_include_directories(biofsi_${name} PUBLIC ${PROJECT_SOURCE_DIR}/solver)
    target_link_libraries(biofsi_${name} PUBLIC biofsi_deps ${A_DEPENDS})
    biofsi_use_pch(biofsi_${name})
  else()
    add_library(biofsi_${name} INTERFACE)
    target_include_directories(biofsi_${name} INTERFACE ${PROJECT_SOURCE_DIR}/solver)
    target_link_libraries(biofsi_${name} INTERFACE biofsi_deps ${A_DEPENDS})
  endif()
endfunction()

biofsi_area(core)
biofsi_area(lattice)
biofsi_area(io DEPENDS biofsi_core)
biofsi_area(units DEPENDS biofsi_core biofsi_lattice)
biofsi_area(lbm DEPENDS biofsi_core biofsi_lattice)
biofsi_area(boundary DEPENDS biofsi_core biofsi_lattice biofsi_lbm)
biofsi_area(flow DEPENDS biofsi_boundary biofsi_core biofsi_io biofsi_lattice biofsi_lbm)
biofsi_area(analysis DEPENDS biofsi_boundary biofsi_flow)
biofsi_area(structure DEPENDS biofsi_core)
biofsi_area(ibm DEPENDS biofsi_flow biofsi_lbm biofsi_structure)
biofsi_area(cilium DEPENDS biofsi_analysis biofsi_core biofsi_flow biofsi_ibm biofsi_io biofsi_lattice
                           biofsi_lbm biofsi_structure biofsi_units)
# The chapter-6 leaves: dpd, membrane and adhesion know nothing of each other; ctc couples them.
biofsi_area(geometry DEPENDS biofsi_core)
biofsi_area(dpd DEPENDS biofsi_core)
biofsi_area(membrane)
biofsi_area(adhesion DEPENDS biofsi_core)
biofsi_area(ctc DEPENDS biofsi_adhesion biofsi_core biofsi_dpd biofsi_geometry biofsi_io biofsi_membrane)

# The command line program: biofsi run|describe SCENE.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(app_sources)
  # The git revision is looked up at every build (a run records it), the build type at configure.
  set(revision_source ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
  add_custom_target(biofsi_git_revision
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${revision_source}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitRevision.cmake
    BYPRODUCTS ${revision_source} COMMENT "git revision")
  add_executable(biofsi ${app_sources} ${revision_source})
  add_dependencies(biofsi biofsi_git_revision)
  biofsi_use_pch(biofsi)
  target_link_libraries(biofsi PRIVATE biofsi_analysis biofsi_boundary biofsi_cilium biofsi_core biofsi_ctc biofsi_dpd
                                     biofsi_flow biofsi_io biofsi_lattice biofsi_lbm biofsi_units)
  target_compile_definitions(biofsi PRIVATE BIOFSI_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif()
