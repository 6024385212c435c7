# One folder per area; each owns its CMakeLists.txt.
foreach(area IN ITEMS unit/graph unit/script unit/model unit/solver unit/plugins unit/simulator
                     integration scenario fuzz bench example_plugin)
  sot_add_subdirectory_if_present(${area})
endforeach()
