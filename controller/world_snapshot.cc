#include "controller/world_snapshot.h"

namespace autonovi {

const char* ToString(NeighborType t) {
  switch (t) {
    case NeighborType::kVehicle: return "vehicle";
    case NeighborType::kCyclist: return "cyclist";
    case NeighborType::kPedestrian: return "pedestrian";
    case NeighborType::kObstruction: return "obstruction";
  }
  return "vehicle";
}

const char* ToString(SignalState s) {
  switch (s) {
    case SignalState::kRed: return "red";
    case SignalState::kYellow: return "yellow";
    case SignalState::kGreenPriority: return "green";
    case SignalState::kGreenMinor: return "green_minor";
    case SignalState::kRedYellow: return "red_yellow";
    case SignalState::kOff: return "off";
    case SignalState::kOffBlinking: return "off_blinking";
  }
  return "off";
}

SignalState ParseSignalState(char c) {
  switch (c) {
    case 'r': return SignalState::kRed;
    case 's': return SignalState::kRed;  // red, but may pass after stopping
    case 'y': return SignalState::kYellow;
    case 'G': return SignalState::kGreenPriority;
    case 'g': return SignalState::kGreenMinor;
    case 'u': return SignalState::kRedYellow;
    case 'o': return SignalState::kOffBlinking;
    case 'O': return SignalState::kOff;
    default: return SignalState::kOff;
  }
}

}  // namespace autonovi
