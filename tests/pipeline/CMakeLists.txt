# Tests of pipeline/ (one <Source>Test.cpp per source file).
