// The files of a run directory that the session writes besides config.json
// (bridge/run_config.h) and ego_log.csv: the two collision logs and
// summary.json. Each has its typed row or struct, its one writer (used by
// bridge/session.cc) and its one reader, next to each other.
//   collisions.csv       AuditHit: CollisionsCsvCells / ReadCollisionsCsv
//   sumo_collisions.csv  SumoCollision: SumoCollisionsCsvCells / ReadSumoCollisionsCsv
//   summary.json         SessionSummary: WriteSessionSummary / ReadSessionSummary
// Readers throw std::runtime_error whose message starts with the file's path
// (and line, for a row): missing or empty file, a missing column, a row with
// the wrong number of fields, a value that is not one the writer writes. A
// last CSV line without its newline (the run was killed while writing it)
// is dropped, as bridge::ReadCsvTable does. SUMO-free.
#pragma once

#include <string>
#include <vector>

#include "bridge/collision_audit.h"

namespace autonovi::bridge {

// ---------------------------------------------------------- collisions.csv --

// The geometric audit, one row per step an actor's box overlaps the ego's.
inline const std::vector<std::string>& CollisionsCsvColumns() {
  static const std::vector<std::string> c = {"time_s",        "other_id",        "other_type", "new_contact",
                                             "ego_speed_mps", "other_speed_mps", "category"};
  return c;
}
// A row's cells in CollisionsCsvColumns() order (times and speeds to 1 ms, 1 mm/s).
std::vector<std::string> CollisionsCsvCells(const AuditHit& h);
std::vector<AuditHit> ReadCollisionsCsv(const std::string& path);

// ----------------------------------------------------- sumo_collisions.csv --

// One collision SUMO reported in a step (Simulation::getCollisions).
struct SumoCollision {
  double time_s = 0.0;
  std::string collider, victim, collider_type, victim_type, type, lane;
  double pos_m = 0.0;
  // The geometric audit sees the ego touching the other party this step
  // (false: SUMO's along-lane check only, e.g. an actor standing off its lane).
  bool geometric_contact = false;
};

inline const std::vector<std::string>& SumoCollisionsCsvColumns() {
  static const std::vector<std::string> c = {"time_s",      "collider", "victim", "collider_type", "victim_type",
                                             "type",        "lane",     "pos_m",  "geometric_contact"};
  return c;
}
std::vector<std::string> SumoCollisionsCsvCells(const SumoCollision& c);
std::vector<SumoCollision> ReadSumoCollisionsCsv(const std::string& path);

// ------------------------------------------------------------ summary.json --

// What the session counted, written when it closes.
struct SessionSummary {
  long steps = 0;            // SUMO steps advanced
  double end_time_s = 0.0;   // simulation time at the close
  long api_calls = 0;        // SUMO API calls of the session
  long audit_contacts = 0;   // distinct geometric contacts (CollisionAudit::contacts)
  long sumo_collisions = 0;  // rows of sumo_collisions.csv
};

// Writes `path` atomically (numbers rounded by unit, bridge::RoundByUnit).
void WriteSessionSummary(const std::string& path, const SessionSummary& s);
// Every key is required; a count must be a non-negative integer.
SessionSummary ReadSessionSummary(const std::string& path);

}  // namespace autonovi::bridge
