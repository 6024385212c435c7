# Linked (as an object library) into tests that count heap allocations: malloc and operator
# new (operator new only in sanitizer builds, where the sanitizers own malloc).
add_library(sot_allocation_counter OBJECT allocation_counter.cc)
target_include_directories(sot_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(SOT_SANITIZE)
  target_compile_definitions(sot_allocation_counter PRIVATE SOT_SANITIZE)
endif()
sot_target_warnings(sot_allocation_counter)
add_library(Sot::allocation_counter ALIAS sot_allocation_counter)

# source_tree.hh, which every test and benchmark can include.
add_library(sot_source_tree INTERFACE)
target_include_directories(sot_source_tree INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sot_source_tree INTERFACE SOT_BUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_library(Sot::source_tree ALIAS sot_source_tree)
