// The run-directory module (experiments/run_dir.h) and its primitives
// (bridge/run_output.h): the file list matches README.md, the schema version
// is written and checked, the one CSV splitter and the one atomic writer.
#include "experiments/run_dir.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bridge/run_config.h"
#include "bridge/session_files.h"
#include "dynamics/vehicle_params.h"
#include "experiments/executor.h"
#include "experiments/replay.h"
#include "experiments/sweep.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(AUTONOVI_TEST_DATA_DIR).parent_path().parent_path();

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The rows of README's run-directory table, as "| `name` | writer | when | purpose |".
std::vector<std::string> ReadmeTableRows() {
  std::istringstream readme(Slurp(kRoot / "README.md"));
  std::vector<std::string> rows;
  bool in_table = false;
  for (std::string line; std::getline(readme, line);) {
    if (line == "| file | written by | when | holds |") {
      in_table = true;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    rows.push_back(line);
  }
  return rows;
}

TEST(RunDir, ReadmeTableIsTheModulesFileList) {
  const auto rows = ReadmeTableRows();
  ASSERT_FALSE(rows.empty()) << "README.md has no run-directory table";
  std::vector<std::string> want;
  for (const RunDirFile& f : RunDirFiles()) {
    want.push_back(std::string("| `") + f.name + "` | " + f.writer + " | " + f.when + " | " + f.purpose + " |");
  }
  EXPECT_EQ(rows, want) << "README.md's run-directory table differs from experiments/run_dir.cc";
}

TEST(RunDir, FileNamesAreUniqueAndFindable) {
  std::set<std::string> names;
  for (const RunDirFile& f : RunDirFiles()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_EQ(FindRunDirFile(f.name), &f);
  }
  EXPECT_EQ(FindRunDirFile("nothing.csv"), nullptr);
}

TEST(RunDir, EveryNamedWriterExists) {
  for (const RunDirFile& f : RunDirFiles()) {
    if (std::string(f.writer) == "SUMO") continue;
    EXPECT_TRUE(fs::is_regular_file(kRoot / f.writer)) << f.name << ": writer " << f.writer;
  }
}

TEST(RunDirSchema, AcceptsAbsentOrKnownVersionRejectsOthersNamingTheFile) {
  EXPECT_EQ(bridge::CheckRunDirSchemaVersion(nlohmann::json::object(), "x/config.json"), 1);
  for (int v = 1; v <= bridge::kRunDirSchemaVersion; ++v) {
    EXPECT_EQ(bridge::CheckRunDirSchemaVersion({{"schema_version", v}}, "x/config.json"), v);
  }
  for (const nlohmann::json& bad : {nlohmann::json(bridge::kRunDirSchemaVersion + 1), nlohmann::json("1"),
                                    nlohmann::json(0), nlohmann::json(1.5)}) {
    try {
      bridge::CheckRunDirSchemaVersion({{"schema_version", bad}}, "x/config.json");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("x/config.json: schema_version"), std::string::npos) << e.what();
    }
  }
}

TEST(RunDirSchema, ReplayRefusesAnUnknownVersion) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_schema";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "config.json") << R"({"schema_version": 99, "session": {"net_file": "n.net.xml"}})";
  try {
    LoadRunRecording(dir.string());
    ADD_FAILURE() << "loaded a run directory of schema version 99";
  } catch (const RunDirError& e) {
    const std::string want = (dir / "config.json").string() + ": schema_version 99 is not known";
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
}

TEST(SplitCsvLine, PlainQuotedEmptyAndTrailingFields) {
  using V = std::vector<std::string>;
  EXPECT_EQ(bridge::SplitCsvLine("a,b,c"), (V{"a", "b", "c"}));
  EXPECT_EQ(bridge::SplitCsvLine(""), (V{""}));
  EXPECT_EQ(bridge::SplitCsvLine("a,,b,"), (V{"a", "", "b", ""}));
  EXPECT_EQ(bridge::SplitCsvLine("\"x, y\",\"say \"\"hi\"\"\",z\r"), (V{"x, y", "say \"hi\"", "z"}));
  // What CsvField writes, SplitCsvLine reads back.
  const V fields = {"plain", "with,comma", "with \"quote\"", ""};
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + bridge::CsvField(fields[i]);
  EXPECT_EQ(bridge::SplitCsvLine(line), fields);
}

TEST(RoundForUnit, PrecisionByTheKeysUnit) {
  using bridge::RoundForUnit;
  EXPECT_EQ(RoundForUnit("travel_time_s", 113.70000000000002), 113.7);
  EXPECT_EQ(nlohmann::json(RoundForUnit("travel_time_s", 113.70000000000002)).dump(), "113.7");
  EXPECT_EQ(RoundForUnit("min_ttc_s", 2.7340867497669015), 2.734);   // 1 ms
  EXPECT_EQ(RoundForUnit("planner_ms", 0.12345678), 0.123);          // 1 us
  EXPECT_EQ(RoundForUnit("distance_m", 76.58988703636584), 76.59);   // 1 mm
  EXPECT_EQ(RoundForUnit("min_gap_m", 1.3249999999999997), 1.325);
  EXPECT_EQ(RoundForUnit("max_speed_mps", 16.69871968900661), 16.699);
  EXPECT_EQ(RoundForUnit("max_abs_accel_mps2", -3.5430096697774895), -3.543);
  EXPECT_EQ(RoundForUnit("max_abs_jerk_mps3", 11.781606188006048), 11.782);
  EXPECT_EQ(RoundForUnit("heading_rad", 1.23456789), 1.2346);        // 0.1 mrad
  EXPECT_EQ(RoundForUnit("yaw_rate_radps", -0.00004), 0.0);          // no -0
  EXPECT_EQ(RoundForUnit("yaw_accel_radps2", 0.98765), 0.9877);
  // Unitless: 4 significant digits, whatever the magnitude.
  EXPECT_EQ(RoundForUnit("ratio", 0.000123456), 0.0001235);
  EXPECT_EQ(RoundForUnit("max_abs", 123456.7), 123500.0);
  EXPECT_EQ(RoundForUnit("drivable_lane_km", 5.999999999), 6.0);
  EXPECT_TRUE(std::isnan(RoundForUnit("x_m", std::nan(""))));
  EXPECT_EQ(RoundForUnit("x_s", HUGE_VAL), HUGE_VAL);
}

TEST(RoundByUnit, OwnKeyElseTheEnclosingOnesUnitIntegersUntouched) {
  const nlohmann::json in = {{"seed", 42},
                             {"steps", 99},
                             {"min_gap_m", {{"vehicle", 1.3249999999999997}, {"cyclist", nullptr}}},
                             {"comfort",
                              {{"lon_accel_mps2", {{"bound", {-4.05, 2.4}}, {"max", 3.214943332759983},
                                                   {"outside_normal_s", 0.9000000000000004}}},
                               {"filter", {{"poly_order", 2}, {"accel_window_s", 0.8}}}}},
                             {"share", 0.33333333},
                             {"name", "a_s"}};
  const nlohmann::json want = {{"seed", 42},
                               {"steps", 99},
                               {"min_gap_m", {{"vehicle", 1.325}, {"cyclist", nullptr}}},
                               {"comfort",
                                {{"lon_accel_mps2", {{"bound", {-4.05, 2.4}}, {"max", 3.215},
                                                     {"outside_normal_s", 0.9}}},
                                 {"filter", {{"poly_order", 2}, {"accel_window_s", 0.8}}}}},
                               {"share", 0.3333},
                               {"name", "a_s"}};
  EXPECT_EQ(bridge::RoundByUnit(in), want);
  EXPECT_TRUE(bridge::RoundByUnit(in)["seed"].is_number_integer());
  EXPECT_EQ(bridge::RoundByUnit(want), want);  // idempotent: a file read and written again stays the same
}

TEST(MetricsFile, NumbersAreRoundedByUnit) {
  RunMetrics m;
  m.travel_time_s = 113.70000000000002;
  m.distance_m = 76.58988703636584;
  m.min_ttc_s = 2.7340867497669015;
  m.min_ttc_actor = "bike0";
  m.min_ttc_time_s = 4.950000000000001;
  const nlohmann::json j = MetricsToJson(m);
  EXPECT_EQ(j["travel_time_s"].dump(), "113.7");
  EXPECT_EQ(j["distance_m"].dump(), "76.59");
  EXPECT_EQ(j["min_ttc_s"].dump(), "2.734");
  EXPECT_EQ(j["min_ttc_time_s"].dump(), "4.95");
}

TEST(WriteFileAtomically, ReplacesWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string p = (dir / "f.json").string();
  bridge::WriteFileAtomically(p, "first version, longer\n");
  bridge::WriteFileAtomically(p, "second\n");
  EXPECT_EQ(Slurp(p), "second\n");
  EXPECT_FALSE(fs::exists(p + ".tmp"));
  try {
    bridge::WriteFileAtomically((dir / "no" / "such" / "f.json").string(), "x");
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "no" / "such" / "f.json").string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace autonovi::experiments

namespace autonovi::experiments {
namespace {

TEST(RunDirSchemaFile, ColumnsAreTheModules) {
  const nlohmann::json schema = nlohmann::json::parse(Slurp(kRoot / "experiments" / "run_dir_schema.json"));
  EXPECT_EQ(schema.at("schema_version").get<int>(), bridge::kRunDirSchemaVersion);
  std::vector<std::string> files;
  for (const auto& [name, cols] : schema.at("csv").items()) {
    files.push_back(name);
    ASSERT_NO_THROW(CsvColumns(name)) << name;
    EXPECT_EQ(cols.get<std::vector<std::string>>(), CsvColumns(name)) << name;
    EXPECT_NE(FindRunDirFile(name), nullptr) << name << " is not in the run-directory file list";
  }
  std::vector<std::string> want = CsvFiles();
  std::sort(files.begin(), files.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(files, want) << "experiments/run_dir_schema.json lists other CSV files than experiments/run_dir.cc";
}

TEST(PlannerCsv, WriterAndReaderAgree) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_planner";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string p = (dir / "planner.csv").string();
  PlannerRow a;
  a.time_s = 1.25;
  a.timing.neighbors = 7;
  a.timing.candidates = 150;
  a.timing.feasible = 120;
  a.timing.collision_checked = 40;
  a.timing.collision_free = 30;
  a.timing.costed = 12;
  a.timing.collision_ms = 0.125;
  a.timing.total_ms = 0.5;
  a.behavior = "lane_follow";
  a.horizon_used_s = 3.0;
  a.emergency = true;
  {
    PlannerCsvWriter w(p);
    w.Write(a);
    a.time_s = 1.3;
    w.Write(a);
  }
  std::istringstream text(Slurp(p));
  std::string header;
  std::getline(text, header);
  EXPECT_EQ(bridge::SplitCsvLine(header), CsvColumns("planner.csv"));
  const auto rows = ReadPlannerCsv(p);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].time_s, 1.3);
  EXPECT_EQ(rows[1].timing.neighbors, 7);
  EXPECT_EQ(rows[1].timing.costed, 12);
  EXPECT_DOUBLE_EQ(rows[1].timing.collision_ms, 0.125);
  EXPECT_EQ(rows[1].behavior, "lane_follow");
  EXPECT_TRUE(rows[1].emergency);
  // A cut last line is dropped; a missing column names the file and line 1.
  std::ofstream(p, std::ios::app) << "1.35,7,150";
  EXPECT_EQ(ReadPlannerCsv(p).size(), 2u);
  std::ofstream(p, std::ios::trunc) << "time_s,neighbors\n0.05,1\n";
  try {
    ReadPlannerCsv(p);
    ADD_FAILURE() << "read a planner.csv without its columns";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p + ":1: no column 'candidates'"), std::string::npos) << e.what();
  }
}

// The error `f` throws (a test failure when it throws none).
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(CollisionsCsv, WriterAndReaderAgreeBadRowsNameFileAndLine) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_collisions";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string p = (dir / "collisions.csv").string();
  bridge::AuditHit a;
  a.time_s = 12.35;
  a.other_id = "bike,1";  // quoted on write
  a.other_type = NeighborType::kCyclist;
  a.new_contact = false;
  a.ego_speed_mps = 8.25;
  a.other_speed_mps = 4.5;
  a.category = bridge::CollisionCategory::kEgoAtFault;
  {
    bridge::CsvWriter w;
    w.Open(p, bridge::CollisionsCsvColumns());
    w.Row(bridge::CollisionsCsvCells(a));
  }
  const std::vector<bridge::AuditHit> rows = bridge::ReadCollisionsCsv(p);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].time_s, 12.35);
  EXPECT_EQ(rows[0].other_id, "bike,1");
  EXPECT_EQ(rows[0].other_type, NeighborType::kCyclist);
  EXPECT_FALSE(rows[0].new_contact);
  EXPECT_DOUBLE_EQ(rows[0].ego_speed_mps, 8.25);
  EXPECT_DOUBLE_EQ(rows[0].other_speed_mps, 4.5);
  EXPECT_EQ(rows[0].category, bridge::CollisionCategory::kEgoAtFault);
  // A row cut by a killed run is dropped; a value the writer never writes
  // names the file, line, column and the values it may hold.
  std::ofstream(p, std::ios::app) << "12.4,car,vehicle";
  EXPECT_EQ(bridge::ReadCollisionsCsv(p).size(), 1u);
  std::ofstream(p, std::ios::trunc) << "time_s,other_id,other_type,new_contact,ego_speed_mps,other_speed_mps,category\n"
                                    << "1.0,car,vehicle,1,2.0,3.0,rear_ended\n1.05,car,vehicle,1,2.0,3.0,crash\n";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadCollisionsCsv(p); }),
            p + ":3: category 'crash' is not one of ego_at_fault, rear_ended, at_insertion, other");
  std::ofstream(p, std::ios::trunc) << "time_s,other_id\n";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadCollisionsCsv(p); }), p + ":1: no column 'other_type'");
  std::ofstream(p, std::ios::trunc) << "";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadCollisionsCsv(p); }), p + ": empty file (no header)");
  EXPECT_EQ(ErrorOf([&] { bridge::ReadCollisionsCsv((dir / "none.csv").string()); }),
            (dir / "none.csv").string() + ": missing or unreadable");
}

TEST(SumoCollisionsCsv, WriterAndReaderAgree) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_sumo_collisions";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string p = (dir / "sumo_collisions.csv").string();
  const bridge::SumoCollision a{3.5, "ego", "ped0", "ego_type", "DEFAULT_PEDTYPE", "sharedLane", "W_C_1", 41.25, true};
  {
    bridge::CsvWriter w;
    w.Open(p, bridge::SumoCollisionsCsvColumns());
    w.Row(bridge::SumoCollisionsCsvCells(a));
    w.Row(bridge::SumoCollisionsCsvCells(bridge::SumoCollision{}));
  }
  const std::vector<bridge::SumoCollision> rows = bridge::ReadSumoCollisionsCsv(p);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].time_s, 3.5);
  EXPECT_EQ(rows[0].collider, "ego");
  EXPECT_EQ(rows[0].victim, "ped0");
  EXPECT_EQ(rows[0].collider_type, "ego_type");
  EXPECT_EQ(rows[0].victim_type, "DEFAULT_PEDTYPE");
  EXPECT_EQ(rows[0].type, "sharedLane");
  EXPECT_EQ(rows[0].lane, "W_C_1");
  EXPECT_DOUBLE_EQ(rows[0].pos_m, 41.25);
  EXPECT_TRUE(rows[0].geometric_contact);
  EXPECT_FALSE(rows[1].geometric_contact);
  std::ofstream(p, std::ios::trunc) << "time_s,collider,victim,collider_type,victim_type,type,lane,pos_m,geometric_contact\n"
                                    << "3.5,ego,ped0,a,b,c,d,x,1\n";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadSumoCollisionsCsv(p); }), p + ":2: pos_m 'x' is not a number");
  std::ofstream(p, std::ios::trunc) << "time_s,collider,victim,collider_type,victim_type,type,lane,pos_m,geometric_contact\n"
                                    << "3.5,ego,ped0,a,b,c,d,1.0\n";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadSumoCollisionsCsv(p); }), p + ":2: 8 fields, the header has 9");
}

TEST(SessionSummaryFile, WrittenAndReadBackMissingOrBadKeyNamesFileAndKey) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_summary";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string p = (dir / "summary.json").string();
  bridge::WriteSessionSummary(p, bridge::SessionSummary{600, 30.0500001, 3612, 2, 3});
  const bridge::SessionSummary s = bridge::ReadSessionSummary(p);
  EXPECT_EQ(s.steps, 600);
  EXPECT_DOUBLE_EQ(s.end_time_s, 30.05);  // rounded to 1 ms (bridge::RoundByUnit)
  EXPECT_EQ(s.api_calls, 3612);
  EXPECT_EQ(s.audit_contacts, 2);
  EXPECT_EQ(s.sumo_collisions, 3);
  nlohmann::json j = nlohmann::json::parse(Slurp(p));
  j.erase("api_calls");
  bridge::WriteJsonFile(p, j);
  EXPECT_EQ(ErrorOf([&] { bridge::ReadSessionSummary(p); }), p + ": api_calls: missing");
  j["api_calls"] = -1;
  bridge::WriteJsonFile(p, j);
  EXPECT_EQ(ErrorOf([&] { bridge::ReadSessionSummary(p); }), p + ": api_calls: expected a non-negative integer, got -1");
  std::ofstream(p, std::ios::trunc) << "{\"steps\": 6";
  EXPECT_EQ(ErrorOf([&] { bridge::ReadSessionSummary(p); }), p + ": not valid JSON (truncated?)");
}

TEST(EgoLog, ExtraCellsMatchTheColumns) {
  EXPECT_EQ(EgoLogExtraCells({}).size(), EgoLogExtraColumns().size());
  EXPECT_EQ(EgoLogExtraCells({true, 1, 0.5, 0.25, 0, "stop", true, 2}).size(), EgoLogExtraColumns().size());
  EXPECT_EQ(EgoLogExtraCells({true, 1, 0.5, 0.25, 0, "stop", true, 2})[4], "stop");
  EXPECT_EQ(EgoLogExtraCells({}).back(), "0");
}

}  // namespace
}  // namespace autonovi::experiments

namespace autonovi::experiments {
namespace {

TEST(RunStatusFile, WrittenAndReadBack) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_status";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(ReadRunStatus(dir.string()).has_value());
  WriteRunStatus(dir.string(), {"running", "", 4242, 99});
  auto s = ReadRunStatus(dir.string());
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->state, "running");
  EXPECT_EQ(s->pid, 4242);
  EXPECT_EQ(s->sumo_pid, 99);
  WriteRunStatus(dir.string(), {"failed", "SUMO died", -1, -1});
  EXPECT_EQ(Slurp(dir / "status.json"), "{\n  \"error\": \"SUMO died\",\n  \"state\": \"failed\"\n}\n");
  s = ReadRunStatus(dir.string());
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->error, "SUMO died");
  EXPECT_EQ(s->pid, -1);
  std::ofstream(dir / "status.json", std::ios::trunc) << "{\"state\": \"done\", \"error\": 3";  // cut off
  EXPECT_FALSE(ReadRunStatus(dir.string()).has_value());
  std::ofstream(dir / "status.json", std::ios::trunc) << "{\"state\": \"done\", \"error\": 3}";
  s = ReadRunStatus(dir.string());
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->state, "done");
  EXPECT_EQ(s->error, "");
}

TEST(ConfigFile, WrittenAndReadBackTheSame) {
  bridge::RunConfig c;
  c.session.backend = bridge::Backend::kLibtraci;
  c.session.net_file = "/n/x.net.xml";
  c.session.route_files = {"/r/a.rou.xml", "/r/b.rou.xml"};
  c.session.step_s = 0.1;
  c.session.seed = 7;
  c.session.extra_args = {"--time-to-teleport", "-1"};
  c.session.ego_log_extra_columns = EgoLogExtraColumns();
  c.session.run_info = {{"scenario", "jaywalk:near"}, {"seed", 7}};
  c.sumo_args = {"-n", "/n/x.net.xml"};
  const nlohmann::json without_ego = bridge::RunConfigToJson(c);
  EXPECT_FALSE(without_ego.contains("ego"));
  EXPECT_EQ(without_ego["schema_version"], bridge::kRunDirSchemaVersion);
  bridge::EgoSpec e;
  e.id = "hero";
  e.vehicle = dynamics::Suv();
  e.route = {"e0", "e1"};
  e.center = Vec2(3.5, -2.25);
  e.heading_rad = 0.5;
  e.speed_mps = 12.5;
  e.max_speed_mps = 20.0;
  c.ego = e;
  const nlohmann::json j = bridge::RunConfigToJson(c);
  const bridge::RunConfig back = bridge::RunConfigFromJson(j, "d/config.json");
  EXPECT_EQ(bridge::RunConfigToJson(back), j);
  ASSERT_TRUE(back.ego.has_value());
  EXPECT_EQ(back.ego->vehicle.name, "suv");
  EXPECT_EQ(back.ego->vehicle.length_m, dynamics::Suv().length_m);
  EXPECT_EQ(back.session.seed, 7);
  EXPECT_EQ(back.session.run_info["scenario"], "jaywalk:near");
  // Absent keys keep their defaults; a wrong type names file and key.
  const bridge::RunConfig empty = bridge::RunConfigFromJson(nlohmann::json::object(), "d/config.json");
  EXPECT_EQ(empty.session.step_s, bridge::SessionConfig{}.step_s);
  EXPECT_FALSE(empty.ego.has_value());
  nlohmann::json bad = j;
  bad["session"]["seed"] = "seven";
  try {
    bridge::RunConfigFromJson(bad, "d/config.json");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "d/config.json: session.seed: expected an integer, got \"seven\"");
  }
}

// A run's metrics with every kind of field set (absent optionals too).
RunMetrics SampleMetrics() {
  RunMetrics m;
  m.info = {"jaywalk:near", "suv", "autonovi", 7};
  m.completed = true;
  m.travel_time_s = 12.35;
  m.distance_m = 160.25;
  m.collisions = 2;
  m.collided_with = {"ped_0", "car_1"};
  m.collisions_ego_at_fault = 1;
  m.collisions_rear_ended = 1;
  m.collision_categories = {"ego_at_fault", "rear_ended"};
  m.sumo_collisions = 1;
  m.depart_delay_s = 0.25;
  m.max_standstill_s = 3.5;
  m.aborted = "";
  m.bridge_warnings = {"SUMO refused a route"};
  m.verdict = Verdict{false, {"ok: completed", "failed: 2 collisions"}};
  m.min_gap_vehicle_m = 0.0;
  m.min_gap_pedestrian_m = 1.5;
  m.min_ttc_s = 0.75;
  m.lane_changes = 3;
  m.max_abs_accel_mps2 = 3.25;
  m.max_abs_lat_accel_mps2 = 0.5;
  m.max_abs_jerk_mps3 = 4.5;
  m.max_speed_mps = 13.5;
  m.planner_ms = Percentiles{1.5, 4.25, 6.0};
  m.steps = 247;
  ComfortReport c;
  c.accel_window_samples = 17;
  c.jerk_window_samples = 31;
  c.lon_accel = {-1.25, 2.5, 0.1, 0.0};
  c.lon_jerk = {-5.0, 5.0, 0.25, 0.5};
  c.emergency_s = 0.75;
  m.comfort = c;
  return m;
}

TEST(MetricsFile, WrittenAndReadBackTheSame) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_metrics";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string error;
  EXPECT_FALSE(ReadMetricsJson(dir.string(), &error).has_value());
  EXPECT_NE(error.find("metrics.json: cannot open"), std::string::npos) << error;
  for (RunMetrics m : {SampleMetrics(), RunMetrics{}}) {
    m.partial = m.completed;
    WriteMetricsJson((dir / "metrics.json").string(), m);
    const auto back = ReadMetricsJson(dir.string(), &error);
    ASSERT_TRUE(back.has_value()) << error;
    EXPECT_EQ(MetricsToJson(*back), MetricsToJson(m));
    EXPECT_EQ(back->partial, m.partial);
    EXPECT_EQ(back->verdict.has_value(), m.verdict.has_value());
    EXPECT_EQ(back->planner_ms.has_value(), m.planner_ms.has_value());
    EXPECT_EQ(back->min_gap_cyclist_m.has_value(), m.min_gap_cyclist_m.has_value());
    EXPECT_EQ(back->comfort.has_value(), m.comfort.has_value());
  }
}

// A run directory of schema version 1 (before metrics.json had the SUMO
// warning counts, who and when of the minimum TTCs, and comfort) is read
// with those unknown; in a version-2 directory they are required; a
// directory of an unknown version is refused naming its config.json.
TEST(MetricsFile, OlderSchemaVersionReadsLateKeysAsUnknownNewerIsRefused) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_metrics_v1";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunMetrics m = SampleMetrics();
  m.min_ttc_actor = "car3";
  m.min_ttc_time_s = 4.5;
  nlohmann::json v1 = MetricsToJson(m);
  for (const char* late : {"sumo_warnings", "sumo_emergency_braking_warnings", "min_ttc_actor", "min_ttc_time_s",
                           "ssm_min_ttc_foe", "ssm_min_ttc_time_s", "comfort"}) {
    ASSERT_TRUE(v1.contains(late)) << late;
    v1.erase(late);
  }
  bridge::WriteJsonFile((dir / "metrics.json").string(), v1);
  const auto config = [&](const nlohmann::json& version) {
    nlohmann::json c = bridge::RunConfigToJson(bridge::RunConfig{});
    if (version.is_null()) {
      c.erase("schema_version");
    } else {
      c["schema_version"] = version;
    }
    bridge::WriteJsonFile((dir / "config.json").string(), c);
  };
  for (const nlohmann::json& old : {nlohmann::json(1), nlohmann::json(nullptr)}) {  // absent: before versioning, 1
    config(old);
    EXPECT_EQ(ReadRunDirSchemaVersion(dir.string()), 1);
    std::string error;
    const auto back = ReadMetricsJson(dir.string(), &error);
    ASSERT_TRUE(back.has_value()) << error;
    EXPECT_FALSE(back->sumo_warnings.has_value());
    EXPECT_FALSE(back->sumo_emergency_braking_warnings.has_value());
    ASSERT_TRUE(back->min_ttc_s.has_value());
    EXPECT_FALSE(back->min_ttc_actor.has_value());
    EXPECT_FALSE(back->min_ttc_time_s.has_value());
    EXPECT_FALSE(back->comfort.has_value());
    EXPECT_DOUBLE_EQ(back->travel_time_s, m.travel_time_s);  // the keys of version 1 as written
    // The tables show the unknown values as null (n/a).
    const auto columns = MetricColumns(*back);
    ASSERT_NE(FindMetric(columns, "sumo_warnings"), nullptr);
    EXPECT_TRUE(FindMetric(columns, "sumo_warnings")->is_null());
    EXPECT_TRUE(FindMetric(columns, "min_ttc_actor")->is_null());
  }
  // Keys of version 1 stay required in a version-1 directory.
  nlohmann::json no_steps = v1;
  no_steps.erase("steps");
  bridge::WriteJsonFile((dir / "metrics.json").string(), no_steps);
  config(1);
  std::string error;
  EXPECT_FALSE(ReadMetricsJson(dir.string(), &error).has_value());
  EXPECT_EQ(error, (dir / "metrics.json").string() + ": steps: missing");
  // The same file in a directory of the current version lacks a key.
  bridge::WriteJsonFile((dir / "metrics.json").string(), v1);
  config(bridge::kRunDirSchemaVersion);
  EXPECT_FALSE(ReadMetricsJson(dir.string(), &error).has_value());
  EXPECT_EQ(error, (dir / "metrics.json").string() + ": min_ttc_actor: missing");  // the first late key read
  // A newer version than this build knows.
  config(bridge::kRunDirSchemaVersion + 1);
  EXPECT_FALSE(ReadMetricsJson(dir.string(), &error).has_value());
  EXPECT_EQ(error, fmt::format("{}: schema_version {} is not known (this build reads 1 to {})",
                               (dir / "config.json").string(), bridge::kRunDirSchemaVersion + 1,
                               bridge::kRunDirSchemaVersion));
}

TEST(MetricsFile, MissingKeyOrWrongTypeIsAnErrorNamingFileAndKey) {
  const nlohmann::json good = MetricsToJson(SampleMetrics());
  const auto error_of = [](const nlohmann::json& j) {
    try {
      MetricsFromJson(j, "d/metrics.json");
    } catch (const RunDirError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(good), "no error");
  nlohmann::json j = good;
  j.erase("travel_time_s");
  EXPECT_EQ(error_of(j), "d/metrics.json: travel_time_s: missing");
  j = good;
  j["min_gap_m"]["vehicle"] = "near";
  EXPECT_EQ(error_of(j), "d/metrics.json: min_gap_m.vehicle: expected a number, got \"near\"");
  j = good;
  j["collisions"] = 1.5;
  EXPECT_EQ(error_of(j), "d/metrics.json: collisions: expected an integer, got 1.5");
  j = good;
  j.erase("verdict");
  EXPECT_EQ(error_of(j), "d/metrics.json: verdict: missing (passed and verdict go together)");
  j = good;
  j["planner_ms"]["p99"] = nullptr;
  EXPECT_NE(error_of(j).find("d/metrics.json: planner_ms:"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("d/metrics.json: expected an object"), std::string::npos);
  j = good;
  j["a_later_key"] = {{"x", 1}};  // keys the reader does not know are ignored
  EXPECT_EQ(error_of(j), "no error");
}

TEST(MetricsFile, ColumnsAreEveryScalarWithNestedKeysJoined) {
  const std::vector<MetricColumn> c = MetricColumns(SampleMetrics());
  std::vector<std::string> keys;
  for (const MetricColumn& m : c) keys.push_back(m.key);
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  for (const char* k : {"completed", "min_gap_m.vehicle", "min_gap_m.cyclist", "planner_ms.p99",
                        "collisions_by_category.rear_ended", "passed", "scenario"}) {
    EXPECT_NE(FindMetric(c, k), nullptr) << k;
  }
  for (const char* k : {"collided_with", "verdict", "min_gap_m", "planner_ms", "partial"}) {
    EXPECT_EQ(FindMetric(c, k), nullptr) << k;
  }
  EXPECT_EQ(*FindMetric(c, "planner_ms.p99"), 4.25);
  EXPECT_TRUE(FindMetric(c, "min_gap_m.cyclist")->is_null());
  EXPECT_EQ(*FindMetric(c, "passed"), false);
  EXPECT_EQ(*FindMetric(c, "comfort.lon_jerk_mps3.max_abs"), 5.0);
  EXPECT_EQ(*FindMetric(c, "comfort.lon_accel_mps2.min"), -1.25);
}

// The lists of `section` in the schema file equal `want`; the message shows
// the line the file should hold.
void ExpectSchemaList(const nlohmann::json& schema, const std::string& section, const std::vector<std::string>& want) {
  ASSERT_TRUE(schema.contains(section)) << "experiments/run_dir_schema.json has no \"" << section << "\"";
  EXPECT_EQ(schema.at(section).get<std::vector<std::string>>(), want)
      << "experiments/run_dir_schema.json \"" << section << "\" differs from the C++ module; it should be:\n  \""
      << section << "\": " << nlohmann::json(want).dump();
}

// Every key metrics.json can hold (the optional ones included), nested keys
// joined with '.', an array as one key, sorted.
std::vector<std::string> MetricKeys() {
  RunMetrics m = SampleMetrics();  // every optional part present
  m.aborted = "aborted";
  m.partial = true;
  std::vector<std::string> keys;
  const std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j,
                                                                                   const std::string& prefix) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (it->is_object()) {
        walk(*it, key);
      } else {
        keys.push_back(key);
      }
    }
  };
  walk(MetricsToJson(m), "");
  std::sort(keys.begin(), keys.end());
  return keys;
}

TEST(RunDirSchemaFile, MetricsSweepRunAndSweepCsvNamesAreTheModules) {
  const nlohmann::json schema = nlohmann::json::parse(Slurp(kRoot / "experiments" / "run_dir_schema.json"));
  ExpectSchemaList(schema, "metrics", MetricKeys());
  ExpectSchemaList(schema, "sweep_run", SweepRunKeys());
  ExpectSchemaList(schema, "sweep_csv", SweepCsvColumns());
}

TEST(RunDirSchemaFile, MetricKeysHoldEveryKeyWritten) {
  const std::vector<std::string> keys = MetricKeys();
  for (const char* k : {"travel_time_s", "min_gap_m.vehicle", "planner_ms.p99", "comfort.lon_accel_mps2.bound",
                        "comfort.filter.method", "verdict", "passed", "aborted", "partial", "collided_with"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  }
}

TEST(SweepRunFile, WrittenAndReadBackTheSame) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_sweep_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(ReadSweepRun(dir.string()).has_value());
  SweepRunRecord r;
  r.params = {{"scenario", "highway:empty"}, {"vehicles_per_km_lane", 12.345678}, {"seed", 3}};
  DemandSummary d;
  d.initial_vehicles = 59;
  d.flow_vehicles = 3;
  d.drivable_lane_km = 5.999999999;
  d.entry_lanes = 3;
  d.warnings = {"no sidewalk"};
  r.demand = d;
  WriteSweepRun(dir.string(), r);
  const auto back = ReadSweepRun(dir.string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->params, r.params);  // inputs as they are (a sweep started again compares them)
  ASSERT_TRUE(back->demand.has_value());
  EXPECT_EQ(back->demand->initial_vehicles, 59);
  EXPECT_EQ(back->demand->flow_vehicles, 3);
  EXPECT_EQ(back->demand->entry_lanes, 3);
  EXPECT_EQ(back->demand->drivable_lane_km, 6.0);  // measured: rounded
  EXPECT_EQ(back->demand->warnings, d.warnings);
  std::ofstream(dir / "sweep_run.json") << R"({"params": {}, "demand": {"cyclists": "two"}})";
  try {
    ReadSweepRun(dir.string());
    ADD_FAILURE() << "read a demand count that is a string";
  } catch (const RunDirError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "sweep_run.json").string() + ": demand.cyclists: expected an integer"),
              std::string::npos)
        << e.what();
  }
}

TEST(TaskExitFile, WrittenAndReadBack) {
  const fs::path dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_dir_test_task_exit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(ReadTaskExit(dir.string()).has_value());
  TaskExit corpus;  // a corpus run's exit.json
  corpus.result = {2, 0, 1.23456789};
  WriteTaskExit((dir / "exit.json").string(), corpus);
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir / "exit.json")),
            (nlohmann::json{{"exit_code", 2}, {"signal", 0}, {"wall_s", 1.235}}));
  auto back = ReadTaskExit(dir.string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->exit_code, 2);
  EXPECT_EQ(back->wall_s, 1.235);
  // An array task's task_exit.json is read before exit.json.
  WriteTaskExit((dir / "task_exit.json").string(), {{-1, 15, 0.5}, true, "7_3", "node1", "/sub/1", 3});
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "task_exit.json"));
  EXPECT_EQ(j.at("slurm_job"), "7_3");
  EXPECT_EQ(j.at("task"), 3);
  back = ReadTaskExit(dir.string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->signal, 15);
}

}  // namespace
}  // namespace autonovi::experiments
