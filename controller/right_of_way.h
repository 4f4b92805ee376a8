// Right of way at junctions, from the network (paper, "Traffic Rules": the ego
// "limits the speed controls until the guiding path is safe").
//
// Whom the ego yields to. A SUMO network carries, for each junction, its
// logic: one <request> per link (a connection through the junction, or a
// pedestrian crossing) with a `response` bit per other link: 1 means "this
// link must yield to that one" (RoadMap::MustYieldTo). netconvert derives it
// from the junction type: priority roads over minor ones (priority,
// priority_stop), the foe from the right (right_before_left), all foes
// (allway_stop), each other (zipper), pedestrians on crossings, and at
// signals the minor-green turns ('g') yielding to the foes that may have
// green at the same time. The ego yields exactly to those links (YieldFoes):
// at a signal only while its own state is green-minor 'g' (a major green 'G'
// is open: SUMO's MSLink::opened lets a link with priority pass); elsewhere
// whenever its response has a bit set. Networks without logic (hand-made maps)
// fall back on geometry: FindFoePaths (every crossing or merging connection).
//
// When it may go: gap acceptance on the foes' predicted arrival times at the
// conflict area (GapAccepted). A foe at distance d from its conflict point,
// moving at v, arrives at t_f = d / max(v, min_foe_speed_mps) (constant speed:
// a foe with priority does not slow for the ego). The ego, d_e from the far
// side of the conflict area (its front to the conflict point along its path,
// plus its length and half the foe lane's width), starting at v0 with the
// acceleration a of a normal start, clears it at
//     t_e = (sqrt(v0^2 + 2 a d_e) - v0) / a
// when its speed through the junction is not bounded. It is: the ego drives
// its path through the junction no faster than v_j, the through speed
// (ThroughSpeed: the internal lanes' limit and sqrt(mu r g) at the path's
// tightest radius, the curve speed the guiding path holds it to). So t_e is
// the time to cover d_e starting at min(v0, v_j) and accelerating at a up to
// v_j; an ego that will slow for a turn is not credited with its approach
// speed (at 17 m/s, 40 m before a left turn taken at 7 m/s, the unbounded
// model clears a 20 m conflict in ~3.3 s, the turn takes ~8.5 s).
// The gap is accepted when every foe arrives later than t_e + t_r, t_r the
// reaction time (1 s: a driver's perception-reaction time, the foe must not
// have to brake; SUMO's junction model uses the same 1 s look-ahead,
// MSLink::blockedByFoe). A foe already in the conflict area rejects the gap.
// With the ego at the line (v0 = 0, d_e ~ 15 m for a left turn, a = 2 m/s^2)
// this asks for a gap of ~4.9 s, close to the 4.1-7.1 s critical headways of
// the US Highway Capacity Manual for turns across or into priority traffic.
// A foe facing red does not come (SUMO's MSLink::opened: a red link is
// closed). At a signal, a foe whose link shows red ('r') or red-yellow ('u')
// for at least the gap t_e + t_r (the light's time to its next phase change,
// FoePath::closed_for_s) is left out when it can still stop before its line
// at foe_stop_decel_mps2, v^2 / (2 b) <= its distance to the line: b = 3 m/s^2,
// the deceleration the ITE yellow-interval formula assumes a driver accepts.
// One that cannot (it runs the red), or one already past its line, stays a foe.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/road_map.h"
#include "controller/world_snapshot.h"

namespace autonovi {

// One foe link of the ego's link and where it meets the ego's path.
struct FoePath {
  ConnectionId connection = kNone;     // kNone for a pedestrian crossing
  LaneId approach_lane = kNone;        // the foe's normal lane entering the junction (kNone: crossing)
  std::vector<LaneId> via;             // its internal lanes (a crossing: the crossing lane)
  Vec2 conflict_point = Vec2::Zero();  // first crossing / merge point with the ego's path
  double conflict_s_m = 0.0;           // foe's arc length along via from the stop line to it
  double ego_conflict_s_m = 0.0;       // ego's arc length along its via from its stop line
  bool merge = false;                  // shares the destination lane instead of crossing
  bool crossing = false;               // a pedestrian crossing
  double closed_for_s = 0.0;           // its link shows red at least this long (0: open or unknown)
};

// Region and lanes the planner must see clear before it may enter.
struct YieldRequest {
  JunctionId junction = kNone;
  ConnectionId ego_connection = kNone;
  std::vector<FoePath> foes;
  std::vector<LaneId> foe_lanes;        // all approach + internal lanes of the foes
  double max_speed_mps = std::numeric_limits<double>::infinity();  // cap until the path is clear
  bool committed = false;               // the ego goes regardless (cannot stop / clear seen)
  double ego_line_distance_m = 0.0;     // ego front to its stop line when requested
};

// True when the junction of `c` carries logic (requests) and c is one of its links.
bool HasJunctionLogic(const RoadMap& map, ConnectionId c);

// The foe links the ego's connection must yield to, from the junction's logic
// (vehicles and pedestrian crossings), with their conflict points.
std::vector<FoePath> YieldFoes(const RoadMap& map, ConnectionId ego_connection);

// How long the foe link `c` stays closed by the light `signal` (the ego's
// next light, whose state string covers every link of its program): its time
// to switch when c's state is red or red-yellow, 0 when it is open or c is
// not one of that light's links.
double ClosedFor(const RoadMap& map, ConnectionId c, const SignalAhead& signal);

// Foe connections of `ego_connection` by geometry alone (no logic): connections
// from other approach edges (lanes open to passenger cars or bicycles, not
// sidewalks) onto normal edges, whose via lanes cross the ego's via lanes, or
// that end on the ego's destination lane (merge). Works on the via centre
// lines (or on the straight segment stop line -> destination start when a
// connection has none).
std::vector<FoePath> FindFoePaths(const RoadMap& map, ConnectionId ego_connection);

struct GapAcceptanceConfig {
  double reaction_time_s = 1.0;     // t_r (see the header)
  double ego_accel_mps2 = 2.0;      // a: a normal start from rest (passenger cars 1.5-2.5 m/s^2)
  double min_foe_speed_mps = 0.1;   // a standing foe still "arrives" (after d / 0.1 s)
  double inside_zone_m = 3.0;       // a foe within this (plus its length) past its
                                    // conflict point is still in the conflict area
  double foe_stop_decel_mps2 = 3.0; // a red foe that can stop at this does (see the header)
};

// The ego as it approaches the conflict areas.
struct EgoAtJunction {
  double line_distance_m = 0.0;  // front bumper to the stop line (<= 0: past it)
  double speed_mps = 0.0;
  double length_m = 4.5;
  double through_speed_mps = std::numeric_limits<double>::infinity();  // v_j (see the header)
};

// The ego's highest speed through the junction on connection c, v_j: the
// smallest speed limit of its internal lanes and the curve speed
// sqrt(lateral_accel_mps2 * r) at the tightest radius r of their centre line
// (curvature over the guiding path's 4 m preview chord, sampled every metre).
// A connection without internal lanes is bounded by its destination lane's limit.
double ThroughSpeed(const RoadMap& map, ConnectionId c, double lateral_accel_mps2);

// Clearing time t_e of a conflict `ego_conflict_s_m` beyond the stop line.
double TimeToClear(const GapAcceptanceConfig& config, const EgoAtJunction& ego,
                   double ego_conflict_s_m, double conflict_width_m);

// Why a gap was refused: the first neighbour found arriving too soon.
struct GapRefusal {
  std::string neighbor;     // its id
  LaneId foe_lane = kNone;  // the foe link's first internal lane (a crossing: the crossing)
  double arrival_s = 0.0;   // its arrival at the conflict area (< 0: in it now)
  double needed_s = 0.0;    // t_e + t_r: the ego's clearing time plus the reaction time
};

// True when every foe of `yield` arrives at its conflict area later than the
// ego clears it plus the reaction time (see the header). When false and `why`
// is given, it names the neighbour that refused the gap.
bool GapAccepted(const RoadMap& map, const GapAcceptanceConfig& config, const YieldRequest& yield,
                 const std::vector<Neighbor>& neighbors, const EgoAtJunction& ego,
                 GapRefusal* why = nullptr);

// True when a neighbour on a foe's approach or via lane reaches that foe's
// conflict point within time_gap_s at its current speed (distance / max(speed,
// 0.1)); neighbours already inside the conflict area (within 3 m past it on the
// via) count as arriving now. (A fixed gap: GapAccepted replaces it in the planner.)
bool FoeArrivesWithin(const RoadMap& map, const YieldRequest& yield,
                      const std::vector<Neighbor>& neighbors, double time_gap_s);

}  // namespace autonovi
