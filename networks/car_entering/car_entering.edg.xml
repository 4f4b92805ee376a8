<?xml version="1.0" encoding="UTF-8"?>
<!-- Main road m0 -> m1: two 3.2 m lanes, same direction, centred on y = 0
     (lane 0 centre y = -1.6, lane 1 centre y = +1.6), 80 km/h. The driveway
     "drive" (one lane, low priority) joins at J from the south. -->
<edges>
    <edge id="m0" from="A" to="J" numLanes="2" speed="22.35" priority="3" spreadType="center"/>
    <edge id="m1" from="J" to="B" numLanes="2" speed="22.35" priority="3" spreadType="center"/>
    <edge id="drive" from="D" to="J" numLanes="1" speed="8.0" priority="1"/>
</edges>
