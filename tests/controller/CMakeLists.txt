# Tests for controller/ (one *_test.cc per source file).
