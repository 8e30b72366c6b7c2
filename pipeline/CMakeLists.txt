# heatcover_pipeline: the CLI (Boost.Program_options), one file per subcommand, and the
# stage orchestration of `run`. The executable is a thin main over it.
add_library(heatcover_pipeline STATIC
  Cli.cpp
  Commands.cpp
  InfoCommand.cpp
  TileCommand.cpp
  ClassifyCommand.cpp
  PlanMission.cpp
  WindAndLaunch.cpp
  PlanDetection.cpp
  Posterior.cpp
  FlightBudget.cpp
  VehicleProfileFile.cpp
  PlanCommand.cpp
  ExportCommand.cpp
  RenderCommand.cpp
  RunCommand.cpp
  RunMission.cpp
  RunOutputs.cpp
  StageOptions.cpp
  TileStageOptions.cpp
  ExportStageOptions.cpp
  GridCli.cpp
  MissionRecording.cpp
  MissionsCommand.cpp
  CoveredCells.cpp
  ResumePositions.cpp
  VectorInput.cpp
  QgisOutputs.cpp
  BenchCommand.cpp
  BenchPaper.cpp
  BenchSpeed.cpp
  BenchTop.cpp
  BenchBest.cpp
  BenchSorties.cpp
)
target_link_libraries(heatcover_pipeline PUBLIC
  heatcover_export heatcover_classify heatcover_plan heatcover_geo heatcover_core
  Boost::program_options Threads::Threads)
target_compile_options(heatcover_pipeline PRIVATE ${HEATCOVER_WARNINGS})

add_executable(heatcover main.cpp)
target_link_libraries(heatcover PRIVATE heatcover_pipeline)
target_compile_options(heatcover PRIVATE ${HEATCOVER_WARNINGS})
install(TARGETS heatcover RUNTIME DESTINATION bin)
