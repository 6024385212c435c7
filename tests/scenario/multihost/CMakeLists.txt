# The case study on three test hosts (network namespaces the tests make; root needed, skipped and
# reported so otherwise). Serial: they pace a simulation at wall time. The netem test is its own,
# skipped where the kernel has no netem, so that the others are never reported as skipped.
foreach(test three_hosts three_hosts_netem)
  sot_test(scenario_${test}_test SOURCES ${test}_test.cc LABELS scenario multihost TIMEOUT 300 RUN_SERIAL
    DEPENDS sot-decision sot-planner sot-simulator sot-openhrp-controller coshell sot-trace-kinematics sot-core
      sot-dynamic sot-pattern-generator sot-force)
endforeach()
