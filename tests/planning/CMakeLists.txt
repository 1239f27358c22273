# OMPL's statistics script, when installed (Debian's libompl-dev does not ship it): the
# benchmark log test then runs it. Point FEWGRASP_OMPL_STATISTICS_SCRIPT at a copy of
# scripts/ompl_benchmark_statistics.py from OMPL's sources to run it anyway.
find_file(FEWGRASP_OMPL_STATISTICS_SCRIPT ompl_benchmark_statistics.py
  PATHS /usr/share/ompl /usr/local/share/ompl /usr/lib/ompl /usr/bin /usr/local/bin
  PATH_SUFFIXES scripts)
if(NOT FEWGRASP_OMPL_STATISTICS_SCRIPT)
  set(FEWGRASP_OMPL_STATISTICS_SCRIPT "")
endif()
fewgrasp_add_test(test_planning SOURCES time_parameterization_test.cpp pick_place_planner_test.cpp dense_validator_test.cpp
  plan_benchmark_test.cpp
  ENVIRONMENT "FEWGRASP_OMPL_STATISTICS_SCRIPT=${FEWGRASP_OMPL_STATISTICS_SCRIPT}")
