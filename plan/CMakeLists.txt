# heatcover_plan: the Heat-Graph, fleets, routes, planners, metrics, benchmarks.
# Knows nothing of GDAL (only core and Eigen).
add_library(heatcover_plan STATIC
  HeatGraph.cpp
  Route.cpp
  PlannerOptionsCheck.cpp
  PlannerRegistry.cpp
  Planners.cpp
  StepPlanner.cpp
  ZigZag.cpp
  Greedy.cpp
  VertexIndex.cpp
  BoxSums.cpp
  Svrec.cpp
  Lookahead.cpp
  Metrics.cpp
  RandomMaps.cpp
  PaperBench.cpp
  Orienteering.cpp
  orienteering/State.cpp
  orienteering/Insertion.cpp
  orienteering/LocalSearch.cpp
  orienteering/Destroy.cpp
  orienteering/Driver.cpp
  orienteering/Parallel.cpp
  orienteering/Proposals.cpp
  orienteering/Async.cpp
  Top.cpp
  Transit.cpp
  Best.cpp
  Wind.cpp
  VehicleModel.cpp
  Separation.cpp
  Sorties.cpp
  Detection.cpp
  DetectionPlan.cpp
)
target_link_libraries(heatcover_plan PUBLIC heatcover_core Eigen3::Eigen Threads::Threads)
target_compile_options(heatcover_plan PRIVATE ${HEATCOVER_WARNINGS})
