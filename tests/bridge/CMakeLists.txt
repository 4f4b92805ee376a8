# Tests for bridge/ (one *_test.cc per source file).
