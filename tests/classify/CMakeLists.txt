# Tests of classify/ (one <Source>Test.cpp per source file).
heatcover_add_gtest(classify_tests
  SOURCES HeatProfileTest.cpp FeaturesTest.cpp SvmTest.cpp ModelFileTest.cpp LabelsTest.cpp LandCoverTest.cpp
  LIBS heatcover_classify heatcover_testsupport
  LABELS unit)
