# Tests of export/ (one <Source>Test.cpp per source file).
