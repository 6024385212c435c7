# Linked (as an object library) into tests that count heap allocations.
add_library(sot_allocation_counter OBJECT allocation_counter.cc)
target_include_directories(sot_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
sot_target_warnings(sot_allocation_counter)
add_library(Sot::allocation_counter ALIAS sot_allocation_counter)
