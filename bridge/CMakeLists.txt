# SUMO adapter: everything SUMO-specific is translated here into project types.
add_library(autonovi_bridge
  net_reader.cc
)
target_include_directories(autonovi_bridge PUBLIC ${AUTONOVI_SOURCE_ROOT})
target_link_libraries(autonovi_bridge
  PUBLIC autonovi_controller autonovi_dynamics fmt::fmt
  PRIVATE tinyxml2::tinyxml2 SUMO::libsumocpp SUMO::libtracicpp)
