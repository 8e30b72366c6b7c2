# Tests of plan/ (one <Source>Test.cpp per source file).
