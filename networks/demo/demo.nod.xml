<?xml version="1.0" encoding="UTF-8"?>
<!-- Demo network for the bridge: a signalised 4-way junction C with sidewalks and
     crossings, and a priority_stop T-junction E with a minor side road.
     Build: scripts/build_demo_net.sh (netconvert). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W"  x="-250.0" y="0.0"    type="priority"/>
    <node id="C"  x="0.0"    y="0.0"    type="traffic_light"/>
    <node id="E"  x="250.0"  y="0.0"    type="priority_stop"/>
    <node id="X"  x="500.0"  y="0.0"    type="priority"/>
    <node id="N"  x="0.0"    y="200.0"  type="priority"/>
    <node id="S"  x="0.0"    y="-200.0" type="priority"/>
    <node id="ES" x="250.0"  y="-150.0" type="priority"/>
</nodes>
