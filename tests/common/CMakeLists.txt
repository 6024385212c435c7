# Linked (as an object library) into tests that count heap allocations: malloc and operator
# new (operator new only in sanitizer builds, where the sanitizers own malloc).
add_library(sot_allocation_counter OBJECT allocation_counter.cc)
target_include_directories(sot_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(SOT_SANITIZE)
  target_compile_definitions(sot_allocation_counter PRIVATE SOT_SANITIZE)
endif()
sot_target_warnings(sot_allocation_counter)
add_library(Sot::allocation_counter ALIAS sot_allocation_counter)
