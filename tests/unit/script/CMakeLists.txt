add_library(sot_script_test_fixture STATIC script_fixture.cc)
target_link_libraries(sot_script_test_fixture PUBLIC Sot::sot_script GTest::gtest)
sot_target_warnings(sot_script_test_fixture)

foreach(test builtins literal_round_trip failing_lines malformed_input completion shell shell_interactive access_policy
    loop_hold)
  sot_test(script_${test}_test SOURCES ${test}_test.cc LIBS sot_script_test_fixture DEPENDS sot-test-entities)
endforeach()
add_dependencies(script_shell_test sot-shell)
add_dependencies(script_shell_interactive_test sot-shell)
target_link_libraries(script_shell_interactive_test PRIVATE util)
