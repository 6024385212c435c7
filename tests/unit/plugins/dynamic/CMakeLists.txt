set(_dynamic_tests outputs laziness errors)
foreach(_test IN LISTS _dynamic_tests)
  sot_test(dynamic_${_test}_test SOURCES dynamic_${_test}_test.cc LIBS Sot::sot_graph Sot::sot_model)
  add_dependencies(dynamic_${_test}_test sot-dynamic)
endforeach()
target_link_libraries(dynamic_laziness_test PRIVATE Sot::allocation_counter)
add_dependencies(dynamic_errors_test sot-test-entities)

# Script-level use, once the script library is part of the build.
if(TARGET Sot::sot_script)
  sot_test(dynamic_script_test SOURCES dynamic_script_test.cc LIBS Sot::sot_script Sot::sot_model)
  add_dependencies(dynamic_script_test sot-dynamic)
endif()
