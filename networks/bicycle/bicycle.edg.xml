<?xml version="1.0" encoding="UTF-8"?>
<!-- Eastbound e0 -> e1 (lanes 0 = outer/right, 1 = inner), westbound r1 -> r0.
     60 km/h limit; bicycles share the road lanes (mixed traffic). -->
<edges>
    <edge id="e0" from="n0" to="n1" numLanes="2" speed="16.67" priority="2"/>
    <edge id="e1" from="n1" to="n2" numLanes="2" speed="16.67" priority="2"/>
    <edge id="r1" from="n2" to="n1" numLanes="2" speed="16.67" priority="2"/>
    <edge id="r0" from="n1" to="n0" numLanes="2" speed="16.67" priority="2"/>
</edges>
