<?xml version="1.0" encoding="UTF-8"?>
<!-- Eastbound e0 -> e1, westbound r1 -> r0; 50 km/h. sidewalkWidth adds lane 0
     as a 2 m sidewalk on each edge, so the road lanes are 1 (outer) and 2 (inner). -->
<edges>
    <edge id="e0" from="n0" to="n1" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="e1" from="n1" to="n2" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="r1" from="n2" to="n1" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="r0" from="n1" to="n0" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
</edges>
