heatcover_add_gtest(core_tests
  SOURCES UnitsTest.cpp AtomicOutputTest.cpp OutputBatchTest.cpp ErrorTest.cpp ErrorContextTest.cpp ThreadsTest.cpp VersionTest.cpp
  LIBS heatcover_core heatcover_testsupport
  LABELS unit)
