#include "bridge/session_files.h"

#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/run_output.h"

namespace autonovi::bridge {

namespace {

// The enum value whose ToString is `text`; throws naming the cell otherwise.
template <typename Enum, size_t N>
Enum Parse(const CsvTable& t, size_t row, size_t col, const Enum (&values)[N]) {
  const std::string& cell = t.rows[row][col];
  std::string known;
  for (const Enum v : values) {
    if (cell == ToString(v)) return v;
    known += (known.empty() ? "" : ", ") + std::string(ToString(v));
  }
  throw std::runtime_error(fmt::format("{}: {} '{}' is not one of {}", t.Where(row), t.header[col], cell, known));
}

// The table of `path` with `columns` found by name (in that order).
CsvTable ReadWithColumns(const std::string& path, const std::vector<std::string>& columns, std::vector<size_t>* col) {
  CsvTable t = ReadCsvTable(path);
  for (const std::string& c : columns) col->push_back(t.Col(c));
  return t;
}

}  // namespace

// ---------------------------------------------------------- collisions.csv --

std::vector<std::string> CollisionsCsvCells(const AuditHit& h) {
  return {CsvNumber(h.time_s, 3),        h.other_id,
          ToString(h.other_type),        h.new_contact ? "1" : "0",
          CsvNumber(h.ego_speed_mps, 3), CsvNumber(h.other_speed_mps, 3),
          ToString(h.category)};
}

std::vector<AuditHit> ReadCollisionsCsv(const std::string& path) {
  static constexpr NeighborType kTypes[] = {NeighborType::kVehicle, NeighborType::kCyclist, NeighborType::kPedestrian,
                                            NeighborType::kObstruction};
  static constexpr CollisionCategory kCategories[] = {CollisionCategory::kEgoAtFault, CollisionCategory::kRearEnded,
                                                      CollisionCategory::kAtInsertion, CollisionCategory::kOther};
  std::vector<size_t> c;
  const CsvTable t = ReadWithColumns(path, CollisionsCsvColumns(), &c);
  std::vector<AuditHit> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    AuditHit h;
    h.time_s = t.Number(i, c[0]);
    h.other_id = t.rows[i][c[1]];
    h.other_type = Parse(t, i, c[2], kTypes);
    h.new_contact = t.Flag(i, c[3]);
    h.ego_speed_mps = t.Number(i, c[4]);
    h.other_speed_mps = t.Number(i, c[5]);
    h.category = Parse(t, i, c[6], kCategories);
    out.push_back(std::move(h));
  }
  return out;
}

// ----------------------------------------------------- sumo_collisions.csv --

std::vector<std::string> SumoCollisionsCsvCells(const SumoCollision& c) {
  return {CsvNumber(c.time_s, 3), c.collider, c.victim, c.collider_type, c.victim_type, c.type,
          c.lane,                 CsvNumber(c.pos_m, 3), c.geometric_contact ? "1" : "0"};
}

std::vector<SumoCollision> ReadSumoCollisionsCsv(const std::string& path) {
  std::vector<size_t> c;
  const CsvTable t = ReadWithColumns(path, SumoCollisionsCsvColumns(), &c);
  std::vector<SumoCollision> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    SumoCollision s;
    s.time_s = t.Number(i, c[0]);
    s.collider = r[c[1]];
    s.victim = r[c[2]];
    s.collider_type = r[c[3]];
    s.victim_type = r[c[4]];
    s.type = r[c[5]];
    s.lane = r[c[6]];
    s.pos_m = t.Number(i, c[7]);
    s.geometric_contact = t.Flag(i, c[8]);
    out.push_back(std::move(s));
  }
  return out;
}

// ------------------------------------------------------------ summary.json --

void WriteSessionSummary(const std::string& path, const SessionSummary& s) {
  const nlohmann::json j = {{"steps", s.steps},
                            {"end_time_s", s.end_time_s},
                            {"api_calls", s.api_calls},
                            {"audit_contacts", s.audit_contacts},
                            {"sumo_collisions", s.sumo_collisions}};
  WriteJsonFile(path, RoundByUnit(j));
}

SessionSummary ReadSessionSummary(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: missing or unreadable", path));
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw std::runtime_error(fmt::format("{}: not valid JSON (truncated?)", path));
  if (!j.is_object()) throw std::runtime_error(fmt::format("{}: expected an object, got {}", path, j.type_name()));
  const auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw std::runtime_error(fmt::format("{}: {}: missing", path, key));
    return j[key];
  };
  const auto count = [&](const char* key) {
    const nlohmann::json& v = need(key);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > std::numeric_limits<long>::max()) {
      throw std::runtime_error(fmt::format("{}: {}: expected a non-negative integer, got {}", path, key, v.dump()));
    }
    return static_cast<long>(v.get<long long>());
  };
  SessionSummary s;
  s.steps = count("steps");
  const nlohmann::json& end = need("end_time_s");
  if (!end.is_number()) {
    throw std::runtime_error(fmt::format("{}: end_time_s: expected a number, got {}", path, end.dump()));
  }
  s.end_time_s = end.get<double>();
  s.api_calls = count("api_calls");
  s.audit_contacts = count("audit_contacts");
  s.sumo_collisions = count("sumo_collisions");
  return s;
}

}  // namespace autonovi::bridge
