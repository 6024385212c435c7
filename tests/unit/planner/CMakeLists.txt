# The footstep planner, checked against the pattern generator's own footprint composition and
# feasibility test (sot_walking), and against HRP-2's half-sitting stance.
sot_test(planner_footstep_test SOURCES footstep_planner_test.cc LIBS Sot::sot_planner sot_walking)
