<?xml version="1.0" encoding="UTF-8"?>
<!-- Jaywalking pedestrian: a straight 400 m urban road, two lanes each direction
     with sidewalks, no crossing (paper, "Experimental Evaluation"). -->
<nodes>
    <node id="n0" x="0.0"   y="0.0" type="priority"/>
    <node id="n1" x="200.0" y="0.0" type="priority"/>
    <node id="n2" x="400.0" y="0.0" type="priority"/>
</nodes>
