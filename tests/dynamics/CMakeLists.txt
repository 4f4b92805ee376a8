# Tests for dynamics/ (one *_test.cc per source file).
autonovi_add_test(profile_test SOURCES profile_test.cc LIBS autonovi_dynamics LABELS dynamics TIMEOUT 120)
autonovi_add_test(pid_test SOURCES pid_test.cc LIBS autonovi_dynamics LABELS dynamics TIMEOUT 120)
autonovi_add_test(physics_model_test SOURCES physics_model_test.cc LIBS autonovi_dynamics LABELS dynamics TIMEOUT 120)
autonovi_add_test(profiling_test SOURCES profiling_test.cc LIBS autonovi_dynamics LABELS dynamics TIMEOUT 300)
