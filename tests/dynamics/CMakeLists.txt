# Tests for dynamics/ (one *_test.cc per source file).
