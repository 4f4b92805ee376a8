# Scenarios, runner CLI (build/bin/autonovi), metrics, suites, sweeps.
add_library(autonovi_experiments
  cli_registry.cc
  run_dir.cc
  replay.cc
  replay_overlay.cc
  scenario.cc
  events.cc
  comfort.cc
  metrics.cc
  demand.cc
  sweep.cc
  runner.cc
  plan_trace.cc
  sumocfg.cc
  outcome.cc
  process_pool.cc
  suite_report.cc
  executor.cc
  corpus.cc
  corpus_report.cc
)
target_include_directories(autonovi_experiments PUBLIC ${AUTONOVI_SOURCE_ROOT})
target_link_libraries(autonovi_experiments
  PUBLIC autonovi_bridge autonovi_controller autonovi_dynamics fmt::fmt
         CLI11::CLI11 nlohmann_json::nlohmann_json)
# metrics.cc parses SUMO's device.ssm output (SUMO-free, tinyxml2).
target_link_libraries(autonovi_experiments PRIVATE tinyxml2::tinyxml2)

# Each sub-command lives in its own cmd_*.cc and registers itself with the
# registry; they are compiled into the executable so registration is kept.
add_executable(autonovi
  main.cc
  cmd_profile.cc
  cmd_replay.cc
  cmd_sweep.cc
  cmd_demo.cc
  cmd_run.cc
  cmd_suite.cc
  cmd_status.cc
  cmd_corpus.cc
)
target_link_libraries(autonovi PRIVATE autonovi_experiments)
