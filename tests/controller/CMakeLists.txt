# Tests for controller/ (one *_test.cc per source file).
add_library(autonovi_test_maps STATIC test_maps.cc)
target_link_libraries(autonovi_test_maps PUBLIC autonovi_controller)
autonovi_add_test(route_test SOURCES route_test.cc LIBS autonovi_controller autonovi_test_maps TIMEOUT 60)
autonovi_add_test(behavior_test SOURCES behavior_test.cc LIBS autonovi_controller autonovi_test_maps TIMEOUT 60)
# Planner stages 3, 5-9 and the planning benchmark.
autonovi_add_test(guiding_path_test SOURCES guiding_path_test.cc LIBS autonovi_controller autonovi_test_maps TIMEOUT 60)
autonovi_add_test(control_obstacle_test SOURCES control_obstacle_test.cc LIBS autonovi_controller TIMEOUT 60)
autonovi_add_test(prediction_test SOURCES prediction_test.cc LIBS autonovi_controller autonovi_test_maps TIMEOUT 60)
autonovi_add_test(traffic_rules_test SOURCES traffic_rules_test.cc LIBS autonovi_controller autonovi_test_maps TIMEOUT 60)
