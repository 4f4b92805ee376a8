<?xml version="1.0" encoding="UTF-8"?>
<!-- Passing a bicycle: a straight 600 m road, two lanes each direction (paper,
     "Experimental Evaluation", Passing a bicycle). Coordinates are the network frame (m). -->
<nodes>
    <node id="n0" x="0.0"   y="0.0" type="priority"/>
    <node id="n1" x="300.0" y="0.0" type="priority"/>
    <node id="n2" x="600.0" y="0.0" type="priority"/>
</nodes>
