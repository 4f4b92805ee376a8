# Tests for experiments/ (one *_test.cc per source file).
