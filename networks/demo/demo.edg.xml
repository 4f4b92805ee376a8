<?xml version="1.0" encoding="UTF-8"?>
<!-- Arterial W-C-E-X: two driving lanes per direction (speed 13.89 m/s = 50 km/h);
     W-C and C-E also carry a sidewalk as lane 0, so their driving lanes are 1 and 2.
     Cross street N-C-S: one driving lane plus sidewalk (11.11 m/s).
     Side road ES-E: one lane, lower priority (stop sign at E). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="W_C" from="W" to="C" priority="3" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="C_W" from="C" to="W" priority="3" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="C_E" from="C" to="E" priority="3" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="E_C" from="E" to="C" priority="3" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="E_X" from="E" to="X" priority="3" numLanes="2" speed="13.89"/>
    <edge id="X_E" from="X" to="E" priority="3" numLanes="2" speed="13.89"/>
    <edge id="N_C" from="N" to="C" priority="2" numLanes="1" speed="11.11" sidewalkWidth="2.0"/>
    <edge id="C_N" from="C" to="N" priority="2" numLanes="1" speed="11.11" sidewalkWidth="2.0"/>
    <edge id="S_C" from="S" to="C" priority="2" numLanes="1" speed="11.11" sidewalkWidth="2.0"/>
    <edge id="C_S" from="C" to="S" priority="2" numLanes="1" speed="11.11" sidewalkWidth="2.0"/>
    <edge id="ES_E" from="ES" to="E" priority="1" numLanes="1" speed="11.11"/>
    <edge id="E_ES" from="E" to="ES" priority="1" numLanes="1" speed="11.11"/>
</edges>
