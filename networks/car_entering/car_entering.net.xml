<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 02:38:35 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="car_entering/car_entering.nod.xml"/>
        <edge-files value="car_entering/car_entering.edg.xml"/>
    </input>

    <output>
        <output-file value="car_entering/car_entering.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <random_number>
        <seed value="1"/>
    </random_number>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-60.00,700.00,0.00" origBoundary="0.00,-60.00,700.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="6.51" length="9.03" shape="301.60,-7.20 301.95,-4.75 303.00,-3.00 304.75,-1.95 307.20,-1.60"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="22.35" length="11.20" shape="296.00,-1.60 307.20,-1.60"/>
        <lane id=":J_1_1" index="1" speed="22.35" length="11.20" shape="296.00,1.60 307.20,1.60"/>
    </edge>

    <edge id="drive" from="D" to="J" priority="1">
        <lane id="drive_0" index="0" speed="8.00" length="52.80" shape="301.60,-60.00 301.60,-7.20"/>
    </edge>
    <edge id="m0" from="A" to="J" priority="3" spreadType="center">
        <lane id="m0_0" index="0" speed="22.35" length="296.00" shape="0.00,-1.60 296.00,-1.60"/>
        <lane id="m0_1" index="1" speed="22.35" length="296.00" shape="0.00,1.60 296.00,1.60"/>
    </edge>
    <edge id="m1" from="J" to="B" priority="3" spreadType="center">
        <lane id="m1_0" index="0" speed="22.35" length="392.80" shape="307.20,-1.60 700.00,-1.60"/>
        <lane id="m1_1" index="1" speed="22.35" length="392.80" shape="307.20,1.60 700.00,1.60"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.20 0.00,-3.20"/>
    <junction id="B" type="dead_end" x="700.00" y="0.00" incLanes="m1_0 m1_1" intLanes="" shape="700.00,-3.20 700.00,3.20"/>
    <junction id="D" type="dead_end" x="300.00" y="-60.00" incLanes="" intLanes="" shape="300.00,-60.00 303.20,-60.00"/>
    <junction id="J" type="priority" x="300.00" y="0.00" incLanes="drive_0 m0_0 m0_1" intLanes=":J_0_0 :J_1_0 :J_1_1" shape="307.20,3.20 307.20,-3.20 304.98,-3.64 304.20,-4.20 303.64,-4.98 303.31,-5.98 303.20,-7.20 300.00,-7.20 299.56,-4.98 299.00,-4.20 298.22,-3.64 297.22,-3.31 296.00,-3.20 296.00,3.20">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>

    <connection from="drive" to="m1" fromLane="0" toLane="0" via=":J_0_0" dir="r" state="m"/>
    <connection from="m0" to="m1" fromLane="0" toLane="0" via=":J_1_0" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="1" toLane="1" via=":J_1_1" dir="s" state="M"/>

    <connection from=":J_0" to="m1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="m1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
