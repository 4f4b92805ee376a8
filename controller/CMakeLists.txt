# AutonoVi planning core. Must never see a SUMO header: it links only
# Eigen, fmt and the SUMO-free dynamics library (profiles A, Phi, S and q).
add_library(autonovi_controller
  geometry.cc
  road_map.cc
  world_snapshot.cc
  # planner stages 3, 5-9 (guiding path, prediction, control obstacles, sampling, cost, planner)
  guiding_path.cc
  prediction.cc
  control_obstacle.cc
  sampling.cc
  cost.cc
  lane_sequence.cc
  tracking.cc
  stop_point.cc
  stop_sources.cc
  world_model.cc
  selection.cc
  stage_clock.cc
  planner.cc
  route.cc
  behavior.cc
  traffic_rules.cc
  right_of_way.cc
)
target_include_directories(autonovi_controller PUBLIC ${AUTONOVI_SOURCE_ROOT})
target_link_libraries(autonovi_controller PUBLIC autonovi_dynamics Eigen3::Eigen fmt::fmt)
