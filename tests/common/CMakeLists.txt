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

# The case study in one process (case_study_run.hh), for the tests and benchmarks of the
# simulated robot over a whole run.
if(TARGET sot_openhrp)
  add_library(sot_case_study_run STATIC case_study_run.cc)
  target_include_directories(sot_case_study_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sot_case_study_run PUBLIC Sot::sot_simulator PRIVATE Sot::sot_openhrp sot_planner Sot::source_tree)
  sot_target_warnings(sot_case_study_run)
  add_library(Sot::case_study_run ALIAS sot_case_study_run)
endif()
