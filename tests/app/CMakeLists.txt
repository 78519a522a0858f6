# Command-line tests of the biofsi program (tests/app/bad_scenes.sh), one
# CTest test per group so a failure names what broke. Registered from
# tests/CMakeLists.txt with add_subdirectory(app).
if(TARGET biofsi)
  foreach(group bad good unstable forcing describe cilium ctc ctc_resume lifecycle sweep)
    add_test(NAME app.${group}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes.sh $<TARGET_FILE:biofsi>
                     ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${group})
    # 180 s: beside three chapter-6 runs the cilium group passed 60 s (the others took up to 38 s).
    set_tests_properties(app.${group} PROPERTIES LABELS unit TIMEOUT 180)
  endforeach()
endif()
