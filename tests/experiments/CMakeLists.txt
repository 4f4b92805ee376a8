# Tests for experiments/ (one *_test.cc per source file).
autonovi_add_test(scenario_test SOURCES scenario_test.cc
  LIBS autonovi_experiments tinyxml2::tinyxml2 LABELS experiments TIMEOUT 120)
# The run-directory module: file list vs README, schema version, CSV splitter,
# atomic writes.
# The runner's SUMO-free parts (the ego's departure lane) on hand-made maps.
autonovi_add_test(runner_test SOURCES runner_test.cc
  LIBS autonovi_experiments autonovi_test_maps LABELS experiments TIMEOUT 60)
autonovi_add_test(run_dir_test SOURCES run_dir_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
# Replay of run directories in sumo-gui (under Xvfb) through the libtraci backend.
autonovi_add_test(replay_test SOURCES replay_test.cc LIBS autonovi_experiments z LABELS experiments TIMEOUT 120)
autonovi_add_test(suite_report_test SOURCES suite_report_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
autonovi_add_test(events_test SOURCES events_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
autonovi_add_test(comfort_test SOURCES comfort_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
autonovi_add_test(metrics_test SOURCES metrics_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 120)
# The plot script's geometry (lateral position, panels) on hand-made lanes.
add_test(NAME plot_runs_unit_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_runs_unit_test.py)
set_tests_properties(plot_runs_unit_test PROPERTIES LABELS experiments TIMEOUT 60)
autonovi_add_test(plot_runs_test SOURCES plot_runs_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 180)
# Density demand and sweeps (issue 6): against the real SUMO / autonovi binary.
autonovi_add_test(demand_test SOURCES demand_test.cc
  LIBS autonovi_experiments LABELS experiments sumo TIMEOUT 120)
autonovi_add_test(sweep_test SOURCES sweep_test.cc
  LIBS autonovi_experiments LABELS experiments sumo TIMEOUT 300)
target_compile_definitions(sweep_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(sweep_test autonovi)
# A SUMO abort in its SSM device: the attempt kept, the run repeated without
# SSM (real SUMO on a generated grid where SUMO 1.15 aborts; about 30 s).
autonovi_add_test(ssm_abort_test SOURCES ssm_abort_test.cc
  LIBS autonovi_experiments LABELS scenario sumo TIMEOUT 300)
# Collision-avoidance properties of issue 5 (bicycle, jaywalk, sudden stop, car
# entering) for all three vehicles against the real SUMO, one run per test.
autonovi_add_test(scenario_safety_test SOURCES scenario_safety_test.cc
  LIBS autonovi_experiments tinyxml2::tinyxml2 LABELS scenario sumo TIMEOUT 120)
# Maneuver properties of issue 5 (dense traffic turn, S-turns, city) for all
# three vehicles against the real SUMO; the S-turns test runs the autonovi
# binary as child processes to compare the vehicles.
autonovi_add_test(scenario_maneuver_test SOURCES scenario_maneuver_test.cc
  LIBS autonovi_experiments LABELS scenario sumo TIMEOUT 240)
target_compile_definitions(scenario_maneuver_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(scenario_maneuver_test autonovi)
# Issue "Any SUMO network": configurations read by SUMO, declared outcomes,
# insertion, surviving SUMO's death (real SUMO and the autonovi binary).
autonovi_add_test(sumocfg_test SOURCES sumocfg_test.cc
  LIBS autonovi_experiments LABELS experiments sumo TIMEOUT 120)
autonovi_add_test(outcome_test SOURCES outcome_test.cc
  LIBS autonovi_experiments LABELS experiments scenario sumo TIMEOUT 600)
target_compile_definitions(outcome_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(outcome_test autonovi)
autonovi_add_test(run_robustness_test SOURCES run_robustness_test.cc
  LIBS autonovi_experiments tinyxml2::tinyxml2 LABELS experiments sumo TIMEOUT 300)
target_compile_definitions(run_robustness_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(run_robustness_test autonovi)
# Broken networks are rejected before SUMO loads them (issue 16): the autonovi
# binary against the real SUMO.
autonovi_add_test(bad_network_test SOURCES bad_network_test.cc
  LIBS nlohmann_json::nlohmann_json LABELS experiments sumo TIMEOUT 120)
target_compile_definitions(bad_network_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(bad_network_test autonovi)
# Bad command-line arguments (issue 14): the autonovi binary exits 2 naming the
# option before anything starts.
autonovi_add_test(cli_test SOURCES cli_test.cc LIBS autonovi_experiments LABELS experiments TIMEOUT 120)
target_compile_definitions(cli_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(cli_test autonovi)
# The corpus (issue 10): case.json, headline maths and the report on
# hand-made run directories (no SUMO) ...
autonovi_add_test(corpus_test SOURCES corpus_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
# ... and a 6-case corpus generated with SUMO's tools and run with both drivers
# against the real SUMO (1-2 minutes on 2 cores).
autonovi_add_test(corpus_run_test SOURCES corpus_run_test.cc
  LIBS autonovi_experiments LABELS experiments sumo corpus TIMEOUT 600)
target_compile_definitions(corpus_run_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>")
add_dependencies(corpus_run_test autonovi)
# The executor without Slurm: task lists, `autonovi task`, status.
autonovi_add_test(executor_test SOURCES executor_test.cc
  LIBS autonovi_experiments LABELS experiments TIMEOUT 60)
# Sweeps on a real Slurm (issue 13). The fixture starts the one-node Slurm of
# scripts/slurm-local.sh (a lease named after this build tree, so parallel
# builds share the daemons) and stops it afterwards; where Slurm cannot run
# (exit 77) it records why and the tests skip saying so.
add_test(NAME slurm_daemons_start
  COMMAND sh -c "'${AUTONOVI_SOURCE_ROOT}/scripts/slurm-local.sh' start --lease '${CMAKE_BINARY_DIR}'; rc=$?; [ $rc -eq 77 ] && exit 0; exit $rc")
add_test(NAME slurm_daemons_stop
  COMMAND "${AUTONOVI_SOURCE_ROOT}/scripts/slurm-local.sh" stop --lease "${CMAKE_BINARY_DIR}")
set_tests_properties(slurm_daemons_start PROPERTIES FIXTURES_SETUP slurm_daemons LABELS slurm TIMEOUT 600)
set_tests_properties(slurm_daemons_stop PROPERTIES FIXTURES_CLEANUP slurm_daemons LABELS slurm TIMEOUT 60)
autonovi_add_test(slurm_test SOURCES slurm_test.cc
  LIBS autonovi_experiments LABELS experiments sumo slurm TIMEOUT 400 FIXTURES slurm_daemons)
target_compile_definitions(slurm_test PRIVATE AUTONOVI_BIN="$<TARGET_FILE:autonovi>"
                                              AUTONOVI_SOURCE_ROOT_DIR="${AUTONOVI_SOURCE_ROOT}")
add_dependencies(slurm_test autonovi)
# Outputs unchanged (issue 17): short runs with both drivers, a sweep, a suite
# and a replay compared byte for byte with tests/experiments/data/golden/
# (paths, wall-clock figures and SUMO's date line normalised; see the script).
add_test(NAME golden_outputs_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden_outputs.py --bin $<TARGET_FILE:autonovi>
          --src ${AUTONOVI_SOURCE_ROOT} --work ${CMAKE_CURRENT_BINARY_DIR}/golden_work)
set_tests_properties(golden_outputs_test PROPERTIES LABELS "experiments;sumo" TIMEOUT 300
  ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
