# Tests of plan/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(plan_opt_tests
  SOURCES OrienteeringTest.cpp OrienteeringMovesTest.cpp TopTest.cpp TransitTest.cpp BestTest.cpp LookaheadTest.cpp
          ParallelSearchTest.cpp
  LIBS heatcover_plan heatcover_testsupport
  LABELS unit)
heatcover_add_gtest(plan_tests
  SOURCES PlannerOptionsCheckTest.cpp GreedyTest.cpp SvrecTest.cpp ZigZagTest.cpp MetricsTest.cpp VertexIndexTest.cpp
          RandomMapsTest.cpp PlannerPropertyTest.cpp PaperBenchTest.cpp BoxSumsTest.cpp
          VehicleModelTest.cpp SeparationTest.cpp SortiesTest.cpp PrecoveredTest.cpp WindTest.cpp
          DetectionTest.cpp DetectionPlanTest.cpp
  LIBS heatcover_plan heatcover_testsupport
  LABELS unit)
heatcover_add_gtest(plan_registry_tests
  SOURCES PlannerRegistryTest.cpp ToyPlanner.cpp
  LIBS heatcover_plan heatcover_testsupport
  LABELS unit)
