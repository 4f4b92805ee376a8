<?xml version="1.0" encoding="UTF-8"?>
<!-- High-density traffic approaching a turn: a four-lane (2+2) arterial from the
     west ending in a signalised cross junction C where the ego turns right
     (south) from the outer lane. -->
<nodes>
    <node id="W" x="-400.0" y="0.0"    type="priority"/>
    <node id="C" x="0.0"    y="0.0"    type="traffic_light"/>
    <node id="E" x="300.0"  y="0.0"    type="priority"/>
    <node id="N" x="0.0"    y="300.0"  type="priority"/>
    <node id="S" x="0.0"    y="-300.0" type="priority"/>
</nodes>
