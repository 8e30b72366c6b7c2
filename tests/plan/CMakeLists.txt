# Tests of plan/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(plan_tests
  SOURCES GreedyTest.cpp SvrecTest.cpp ZigZagTest.cpp MetricsTest.cpp VertexIndexTest.cpp
          RandomMapsTest.cpp PlannerPropertyTest.cpp
  LIBS heatcover_plan heatcover_testsupport
  LABELS unit)
