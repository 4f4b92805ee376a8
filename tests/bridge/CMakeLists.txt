# Tests for bridge/ (one *_test.cc per source file).
autonovi_add_test(net_reader_test SOURCES net_reader_test.cc LIBS autonovi_bridge TIMEOUT 60)
