# Ego vehicle dynamics: physics model, profiles A/Phi/S, PID, kinematic q.
# Must never see a SUMO header: it links only Eigen and fmt.
add_library(autonovi_dynamics
  vehicle_params.cc
  profile.cc
  physics_model.cc
  profiling.cc
  pid.cc
)
target_include_directories(autonovi_dynamics PUBLIC ${AUTONOVI_SOURCE_ROOT})
target_link_libraries(autonovi_dynamics PUBLIC Eigen3::Eigen fmt::fmt)
