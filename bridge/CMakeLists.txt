# SUMO adapter: everything SUMO-specific is translated here into project types.
# Only libsumo_backend.cc and libtraci_backend.cc include SUMO headers; the
# public headers (net_reader.h, session.h, perception.h, collision_audit.h,
# run_output.h, run_config.h, session_files.h, child_process.h) are SUMO-free.
add_library(autonovi_bridge
  net_reader.cc
  net_validate.cc
  perception.cc
  collision_audit.cc
  run_output.cc
  session_files.cc
  run_config.cc
  step_profile.cc
  session.cc
  libsumo_backend.cc
  libtraci_backend.cc
  child_process.cc
)
target_include_directories(autonovi_bridge PUBLIC ${AUTONOVI_SOURCE_ROOT})
target_link_libraries(autonovi_bridge
  PUBLIC autonovi_controller autonovi_dynamics fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE tinyxml2::tinyxml2 SUMO::libsumocpp SUMO::libtracicpp)
