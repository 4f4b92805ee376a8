<?xml version="1.0" encoding="UTF-8"?>
<!-- Three 3.5 m lanes (0 right, 1 middle, 2 left), 30 m/s, centred on y = 0:
     lane centres at y = -3.5, 0, +3.5. -->
<edges>
    <edge id="hw0" from="h0" to="h1" numLanes="3" speed="30.0" priority="3" width="3.5" spreadType="center"/>
    <edge id="hw1" from="h1" to="h2" numLanes="3" speed="30.0" priority="3" width="3.5" spreadType="center"/>
</edges>
