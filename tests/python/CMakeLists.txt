# The Python package's tests (pytest under ctest, Debian's /usr/bin/python3), against the build
# tree's package (PYTHONPATH) and real processes: omniNames, sot-simulator with the SoT,
# sot-planner. Each file is one ctest test, one Python process: the ORB of a process reaches one
# naming service.
if(NOT TARGET _sot)
  return()
endif()
set(_python_env
  "PYTHONPATH=${SOT_PYTHON_DIR}" "SOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SOT_BINARY_DIR=${PROJECT_BINARY_DIR}"
  "SOT_PLUGIN_PATH=${SOT_PLUGIN_OUTPUT_DIR}" "PYTHONDONTWRITEBYTECODE=1")
function(sot_python_test name file labels timeout)
  sot_test_wanted(_wanted "${labels}")
  if(NOT _wanted)
    return()
  endif()
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider -rs ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_python_env}" LABELS "${labels}" TIMEOUT ${timeout})
endfunction()
sot_python_test(python_local_test test_local.py "unit;python" 120)
sot_python_test(python_coshell_test test_coshell.py "integration;python" 300)
sot_python_test(python_objects_test test_objects.py "integration;python" 300)
sot_python_test(python_examples_test test_examples.py "scenario;python" 300)
sot_python_test(python_operator_test test_operator.py "scenario;python" 300)
