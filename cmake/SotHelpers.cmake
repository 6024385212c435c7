# Helpers shared by every folder of the project.


# Warnings are errors on our own code, never on third-party headers.
function(sot_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(SOT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    # GCC's -Wmaybe-uninitialized is known to misfire under the sanitizers' instrumentation (inside
    # <regex> and Eigen, here); the normal build keeps it as an error.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# A shared library of the engine (libsot_NAME.so), exported in the CMake package.
function(sot_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} SHARED ${ARG_SOURCES})
  add_library(Sot::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  sot_target_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY SOT_EXPORTED_TARGETS ${name})
  install(TARGETS ${name} EXPORT SotTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()


set(SOT_TEST_LABELS "" CACHE STRING
  "Build and register only the tests carrying one of these labels (;-separated); empty: all")

# Sets `out` TRUE when a test with these labels is to be built: SOT_TEST_LABELS is empty or holds
# one of them.
function(sot_test_wanted out labels)
  set(_wanted TRUE)
  if(SOT_TEST_LABELS)
    set(_wanted FALSE)
    foreach(_label IN LISTS labels)
      if(_label IN_LIST SOT_TEST_LABELS)
        set(_wanted TRUE)
      endif()
    endforeach()
  endif()
  set(${out} ${_wanted} PARENT_SCOPE)
endfunction()

# A GoogleTest executable registered with ctest.
#   sot_test(NAME SOURCES … [LIBS …] [LABELS …] [DEPENDS targets it runs or loads]
#            [INCLUDES dirs] [TIMEOUT s] [RUN_SERIAL])
# Tests without a label are unit tests (also run in the sanitizer tree). A test none of whose
# labels is in SOT_TEST_LABELS is not built at all.
function(sot_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;LIBS;LABELS;DEPENDS;INCLUDES" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  sot_test_wanted(_wanted "${ARG_LABELS}")
  if(NOT _wanted)
    return()
  endif()
  find_package(GTest REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main Sot::source_tree ${ARG_LIBS})
  if(ARG_INCLUDES)
    target_include_directories(${name} PRIVATE ${ARG_INCLUDES})
  endif()
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  sot_target_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} RUN_SERIAL ${ARG_RUN_SERIAL}
    ENVIRONMENT "SOT_PLUGIN_PATH=${SOT_PLUGIN_OUTPUT_DIR};SOT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SOT_BINARY_DIR=${PROJECT_BINARY_DIR}")
  # A GTEST_SKIP() is reported by ctest as "Skipped", not "Passed". A matching skip expression
  # wins over a failing exit code in ctest, so the expression only matches GoogleTest's list of
  # skipped tests at the very end of the output: when the list of failed tests follows it, the
  # run stays a failure.
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION
    "\\[  SKIPPED \\] [^\n]*, listed below:\n(\\[  SKIPPED \\] [^\n]*\n)*(\n  YOU HAVE [0-9]+ DISABLED TESTS?\n\n)?$")
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# A benchmark executable (never run by ctest: figures are printed, not asserted).
function(sot_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark Sot::source_tree ${ARG_LIBS})
  sot_target_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

include(SotPlugin)
