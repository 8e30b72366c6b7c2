# Tests of classify/ (one <Source>Test.cpp per source file).
