# Tests of geo/ (one <Source>Test.cpp per source file).
