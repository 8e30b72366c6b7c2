# Tests of robustness/ (one <Source>Test.cpp per source file).
