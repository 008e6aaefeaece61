# Pattern values against POV-Ray's, kept beside each probe scene (scripts/pattern-probe.py): every
# drawn pattern must keep its share of the 2000 points equal to 1e-6 (docs/textures.md).
find_package(Python3 COMPONENTS Interpreter)
if(TARGET strale AND Python3_Interpreter_FOUND)
  add_test(NAME PatternProbes.ValuesEqualPovRay
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/pattern-probe.py --check
                   --strale $<TARGET_FILE:strale>)
  set_tests_properties(PatternProbes.ValuesEqualPovRay PROPERTIES TIMEOUT 300)
endif()
