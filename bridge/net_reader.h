// Reader of SUMO road networks (.net.xml, SUMO 1.15 format) into the
// controller's RoadMap value types (controller/road_map.h).
//
// What is read:
//   * <junction>: id, type, x/y, shape, incLanes, intLanes (all junctions,
//     internal ones included; they are referred to by internal edges);
//   * <edge>: id, function (normal / internal / crossing / walkingarea /
//     connector), from/to (internal edges: the junction named by the id prefix
//     ":J_..."), priority, and its <lane>s: id, index, shape (centre line in the
//     direction of travel), length, width (default 3.2 m), speed (m/s),
//     allow/disallow (space separated vClass lists);
//   * <connection>: from/to edge plus fromLane/toLane indices -> lanes, via
//     (internal lane), dir, state, tl, linkIndex. Connections that start on an
//     internal lane are kept too: they chain the internal lanes of one path.
//   * <tlLogic>, <roundabout>, <param> ... are ignored.
//
// Stop lines: a lane that ends at a junction stops at its end
// (RoadMap::StopLineS).
//
// Failure contract: every problem throws std::runtime_error whose message is
// "FILE:LINE: problem" (LINE is the line of the offending element; 0 when the
// file cannot be opened or parsed at all). Problems: missing/unreadable file,
// malformed XML, root element not <net>, a missing required attribute, a
// malformed number or shape, a reference to an unknown edge, lane or junction.
#pragma once

#include <string>

#include "controller/road_map.h"

namespace autonovi::bridge {

// Reads `path` and returns the finalized map (RoadMap::Finalize() called).
RoadMap ReadNet(const std::string& path);

// The same from the text of a network; `name` stands for the file in errors.
RoadMap ReadNetXml(const std::string& xml, const std::string& name);

}  // namespace autonovi::bridge
