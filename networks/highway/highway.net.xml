<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 02:38:35 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway/highway.nod.xml"/>
        <edge-files value="highway/highway.edg.xml"/>
    </input>

    <output>
        <output-file value="highway/highway.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id=":h1_0" function="internal">
        <lane id=":h1_0_0" index="0" speed="30.00" length="0.10" width="3.50" shape="1000.00,-3.50 1000.00,-3.50"/>
        <lane id=":h1_0_1" index="1" speed="30.00" length="0.10" width="3.50" shape="1000.00,0.00 1000.00,0.00"/>
        <lane id=":h1_0_2" index="2" speed="30.00" length="0.10" width="3.50" shape="1000.00,3.50 1000.00,3.50"/>
    </edge>

    <edge id="hw0" from="h0" to="h1" priority="3" spreadType="center">
        <lane id="hw0_0" index="0" speed="30.00" length="1000.00" width="3.50" shape="0.00,-3.50 1000.00,-3.50"/>
        <lane id="hw0_1" index="1" speed="30.00" length="1000.00" width="3.50" shape="0.00,0.00 1000.00,0.00"/>
        <lane id="hw0_2" index="2" speed="30.00" length="1000.00" width="3.50" shape="0.00,3.50 1000.00,3.50"/>
    </edge>
    <edge id="hw1" from="h1" to="h2" priority="3" spreadType="center">
        <lane id="hw1_0" index="0" speed="30.00" length="1000.00" width="3.50" shape="1000.00,-3.50 2000.00,-3.50"/>
        <lane id="hw1_1" index="1" speed="30.00" length="1000.00" width="3.50" shape="1000.00,0.00 2000.00,0.00"/>
        <lane id="hw1_2" index="2" speed="30.00" length="1000.00" width="3.50" shape="1000.00,3.50 2000.00,3.50"/>
    </edge>

    <junction id="h0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,5.25 0.00,-5.25"/>
    <junction id="h1" type="priority" x="1000.00" y="0.00" incLanes="hw0_0 hw0_1 hw0_2" intLanes=":h1_0_0 :h1_0_1 :h1_0_2" shape="1000.00,5.25 1000.00,-5.25 1000.00,5.25">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="h2" type="dead_end" x="2000.00" y="0.00" incLanes="hw1_0 hw1_1 hw1_2" intLanes="" shape="2000.00,-5.25 2000.00,5.25"/>

    <connection from="hw0" to="hw1" fromLane="0" toLane="0" via=":h1_0_0" dir="s" state="M"/>
    <connection from="hw0" to="hw1" fromLane="1" toLane="1" via=":h1_0_1" dir="s" state="M"/>
    <connection from="hw0" to="hw1" fromLane="2" toLane="2" via=":h1_0_2" dir="s" state="M"/>

    <connection from=":h1_0" to="hw1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1_0" to="hw1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h1_0" to="hw1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
