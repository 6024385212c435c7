# The viewer's page in headless Chromium (Debian's), driven by playwright-core from viewer/'s npm
# packages (scripts/setup installs them), against real processes: omniNames, sot-simulator with
# the SoT, sot-viewer. Each file is one ctest test, run alone: Chromium renders in software and
# takes the machine's cores while it does.
find_program(SOT_NODE node)
function(sot_browser_test name file timeout)
  sot_test_wanted(_wanted "browser;scenario")
  if(NOT _wanted)
    return()
  endif()
  if(NOT SOT_NODE)
    message(FATAL_ERROR "node is needed for the browser tests (scripts/setup installs nodejs)")
  endif()
  add_test(NAME ${name} COMMAND ${SOT_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "SOT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SOT_BINARY_DIR=${PROJECT_BINARY_DIR};SOT_PLUGIN_PATH=${SOT_PLUGIN_OUTPUT_DIR}"
    LABELS "browser;scenario" TIMEOUT ${timeout} RUN_SERIAL TRUE)
endfunction()
sot_browser_test(viewer_browser_live_test viewer_live.test.mjs 300)
sot_browser_test(viewer_browser_replay_test viewer_replay.test.mjs 300)
sot_browser_test(viewer_browser_load_test viewer_load.test.mjs 300)
