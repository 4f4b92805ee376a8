<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 02:38:35 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="jaywalk/jaywalk.nod.xml"/>
        <edge-files value="jaywalk/jaywalk.edg.xml"/>
    </input>

    <output>
        <output-file value="jaywalk/jaywalk.net.xml"/>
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

    <pedestrian>
        <walkingareas value="true"/>
    </pedestrian>

    <random_number>
        <seed value="1"/>
    </random_number>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id=":n0_w0" function="walkingarea">
        <lane id=":n0_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.80" width="2.00" shape="0.00,-6.40 0.00,-8.40 0.00,8.40 0.00,6.40"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" shape="200.00,4.80 200.00,4.80"/>
        <lane id=":n1_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.10" shape="200.00,1.60 200.00,1.60"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" shape="200.00,-4.80 200.00,-4.80"/>
        <lane id=":n1_2_1" index="1" disallow="pedestrian" speed="13.89" length="0.10" shape="200.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="2.00" shape="200.00,6.40 200.00,8.40 200.00,6.40"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="2.00" shape="200.00,-6.40 200.00,-8.40 200.00,-6.40"/>
    </edge>
    <edge id=":n2_w0" function="walkingarea">
        <lane id=":n2_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.80" width="2.00" shape="400.00,6.40 400.00,8.40 400.00,-8.40 400.00,-6.40"/>
    </edge>

    <edge id="e0" from="n0" to="n1" priority="2">
        <lane id="e0_0" index="0" allow="pedestrian" speed="13.89" length="200.00" width="2.00" shape="0.00,-7.40 200.00,-7.40"/>
        <lane id="e0_1" index="1" disallow="pedestrian" speed="13.89" length="200.00" shape="0.00,-4.80 200.00,-4.80"/>
        <lane id="e0_2" index="2" disallow="pedestrian" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="2">
        <lane id="e1_0" index="0" allow="pedestrian" speed="13.89" length="200.00" width="2.00" shape="200.00,-7.40 400.00,-7.40"/>
        <lane id="e1_1" index="1" disallow="pedestrian" speed="13.89" length="200.00" shape="200.00,-4.80 400.00,-4.80"/>
        <lane id="e1_2" index="2" disallow="pedestrian" speed="13.89" length="200.00" shape="200.00,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="r0" from="n1" to="n0" priority="2">
        <lane id="r0_0" index="0" allow="pedestrian" speed="13.89" length="200.00" width="2.00" shape="200.00,7.40 0.00,7.40"/>
        <lane id="r0_1" index="1" disallow="pedestrian" speed="13.89" length="200.00" shape="200.00,4.80 0.00,4.80"/>
        <lane id="r0_2" index="2" disallow="pedestrian" speed="13.89" length="200.00" shape="200.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="r1" from="n2" to="n1" priority="2">
        <lane id="r1_0" index="0" allow="pedestrian" speed="13.89" length="200.00" width="2.00" shape="400.00,7.40 200.00,7.40"/>
        <lane id="r1_1" index="1" disallow="pedestrian" speed="13.89" length="200.00" shape="400.00,4.80 200.00,4.80"/>
        <lane id="r1_2" index="2" disallow="pedestrian" speed="13.89" length="200.00" shape="400.00,1.60 200.00,1.60"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="r0_0 r0_1 r0_2" intLanes="" shape="0.00,0.00 0.00,8.40 0.00,0.00"/>
    <junction id="n1" type="priority" x="200.00" y="0.00" incLanes="r1_0 r1_1 r1_2 e0_0 e0_1 e0_2" intLanes=":n1_0_0 :n1_0_1 :n1_2_0 :n1_2_1" shape="200.00,8.40 200.00,-8.40 200.00,8.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="400.00" y="0.00" incLanes="e1_0 e1_1 e1_2" intLanes="" shape="400.00,0.00 400.00,-8.40 400.00,0.00"/>

    <connection from="e0" to="e1" fromLane="1" toLane="1" via=":n1_2_0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="2" toLane="2" via=":n1_2_1" dir="s" state="M"/>
    <connection from="r1" to="r0" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="M"/>
    <connection from="r1" to="r0" fromLane="2" toLane="2" via=":n1_0_1" dir="s" state="M"/>

    <connection from=":n1_0" to="r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="r0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_2" to="e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2" to="e1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":n0_w0" to="e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r0" to=":n0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to="r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e0" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w0" to="r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
