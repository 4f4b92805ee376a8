<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 02:38:36 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="city/city.nod.xml"/>
        <edge-files value="city/city.edg.xml"/>
        <connection-files value="city/city.con.xml"/>
    </input>

    <output>
        <output-file value="city/city.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,450.00,450.00" origBoundary="0.00,0.00,450.00,450.00" projParameter="!"/>

    <edge id=":n00_0" function="internal">
        <lane id=":n00_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":n00_1" function="internal">
        <lane id=":n00_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":n00_w0" function="walkingarea">
        <lane id=":n00_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="2.00" shape="5.20,-3.20 5.20,-5.20 1.88,-4.94 -0.76,-4.14 -2.76,-2.76 -4.14,-0.76 -4.94,1.88 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":n00_w1" function="walkingarea">
        <lane id=":n00_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.41" width="2.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="-1.60,160.40 -1.60,139.60"/>
    </edge>
    <edge id=":n01_1" function="internal">
        <lane id=":n01_1_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="-1.60,160.40 -1.05,155.15 0.60,151.40 3.35,149.15 7.20,148.40"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="7.20,154.80 4.75,155.15 3.00,156.20 2.88,156.40"/>
    </edge>
    <edge id=":n01_3" function="internal">
        <lane id=":n01_3_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="7.20,151.60 3.35,150.85 0.60,148.60 -1.05,144.85 -1.60,139.60"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="2.88,156.40 1.95,157.95 1.60,160.40"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="1.60,139.60 1.95,142.05 3.00,143.80 4.75,144.85 7.20,145.20"/>
    </edge>
    <edge id=":n01_5" function="internal">
        <lane id=":n01_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="1.60,139.60 1.60,160.40"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="e_01_02 e_02_01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,158.40 -3.20,158.40"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="e_01_11 e_11_01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="5.20,143.60 5.20,156.40"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="e_01_00 e_00_01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="-3.20,141.60 3.20,141.60"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="4.00" shape="-3.20,143.60 -3.20,139.60 -5.20,139.60 -5.20,160.40 -3.20,160.40 -3.20,156.40"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.20,160.40 5.20,160.40 7.20,158.40 7.20,156.40 5.98,156.51 4.98,156.84 4.20,157.40 3.64,158.18 3.31,159.18"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.20,143.60 7.20,141.60 5.20,139.60 3.20,139.60 3.31,140.82 3.64,141.82 4.20,142.60 4.98,143.16 5.98,143.49"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="-1.60,307.20 -1.60,292.80"/>
    </edge>
    <edge id=":n02_1" function="internal">
        <lane id=":n02_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="-1.60,307.20 -1.05,303.35 0.60,300.60 3.35,298.95 7.20,298.40"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="7.20,301.60 4.75,301.95 3.00,303.00 2.88,303.20"/>
    </edge>
    <edge id=":n02_3" function="internal">
        <lane id=":n02_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="7.20,301.60 3.35,301.05 0.60,299.40 -1.05,296.65 -1.60,292.80"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="2.88,303.20 1.95,304.75 1.60,307.20"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="1.60,292.80 1.95,295.25 3.00,297.00 4.75,298.05 7.20,298.40"/>
    </edge>
    <edge id=":n02_5" function="internal">
        <lane id=":n02_5_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="1.60,292.80 1.60,307.20"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="e_02_03 e_03_02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,305.20 -3.20,305.20"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="e_02_12 e_12_02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="5.20,296.80 5.20,303.20"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="e_02_01 e_01_02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="-3.20,294.80 3.20,294.80"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="-3.20,296.80 -3.20,292.80 -5.20,292.80 -5.20,307.20 -3.20,307.20 -3.20,303.20"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.20,307.20 5.20,307.20 7.20,305.20 7.20,303.20 5.98,303.31 4.98,303.64 4.20,304.20 3.64,304.98 3.31,305.98"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.20,296.80 7.20,294.80 5.20,292.80 3.20,292.80 3.31,294.02 3.64,295.02 4.20,295.80 4.98,296.36 5.98,296.69"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="5.20,451.60 2.22,451.18 0.10,449.90 -1.17,447.78 -1.60,444.80"/>
    </edge>
    <edge id=":n03_1" function="internal">
        <lane id=":n03_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="1.60,444.80 1.82,446.38 2.50,447.50 3.62,448.17 5.20,448.40"/>
    </edge>
    <edge id=":n03_w0" function="walkingarea">
        <lane id=":n03_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="2.00" shape="-3.20,444.80 -5.20,444.80 -4.94,448.12 -4.14,450.76 -2.76,452.76 -0.76,454.14 1.88,454.94 5.20,455.20 5.20,453.20 2.63,452.97 0.53,452.27 -1.10,451.10 -2.27,449.47 -2.97,447.37"/>
    </edge>
    <edge id=":n03_w1" function="walkingarea">
        <lane id=":n03_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.41" width="2.00" shape="5.20,446.80 5.20,444.80 3.20,444.80 3.26,445.41 3.42,445.91 3.70,446.30 4.09,446.58 4.59,446.74"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="148.40,7.20 148.05,4.75 147.00,3.00 145.25,1.95 142.80,1.60"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="148.40,7.20 148.95,3.35 150.60,0.60 153.35,-1.05 157.20,-1.60"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="157.20,1.60 154.75,1.95 153.00,3.00 152.88,3.20"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="157.20,1.60 142.80,1.60"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="152.88,3.20 151.95,4.75 151.60,7.20"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="142.80,-1.60 157.20,-1.60"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="142.80,-1.60 146.65,-1.05 146.80,-0.96"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="146.80,-0.96 149.40,0.60 151.05,3.35 151.60,7.20"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="e_10_11 e_11_10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="153.20,5.20 146.80,5.20"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="e_10_20 e_20_10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="155.20,-3.20 155.20,3.20"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="e_10_00 e_00_10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="144.80,3.20 144.80,-3.20"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="142.80,3.20 142.80,5.20 144.80,7.20 146.80,7.20 146.69,5.98 146.36,4.98 145.80,4.20 145.02,3.64 144.02,3.31"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="153.20,7.20 155.20,7.20 157.20,5.20 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.31,5.98"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="153.20,-3.20 157.20,-3.20 157.20,-5.20 142.80,-5.20 142.80,-3.20 146.80,-3.20"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="148.40,160.40 148.05,157.95 147.00,156.20 146.80,156.08"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="148.40,160.40 148.40,139.60"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="148.40,160.40 148.95,155.15 149.06,154.89"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="146.80,156.08 145.25,155.15 142.80,154.80"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="149.06,154.89 150.60,151.40 153.35,149.15 157.20,148.40"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="157.20,154.80 154.75,155.15 153.00,156.20 152.88,156.40"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="157.20,154.80 142.80,154.80"/>
        <lane id=":n11_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="157.20,151.60 142.80,151.60"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="157.20,151.60 153.56,150.89"/>
    </edge>
    <edge id=":n11_16" function="internal">
        <lane id=":n11_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="152.88,156.40 151.95,157.95 151.60,160.40"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="153.56,150.89 153.35,150.85 150.60,148.60 148.95,144.85 148.40,139.60"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="151.60,139.60 151.95,142.05 153.00,143.80 153.20,143.92"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="151.60,139.60 151.60,160.40"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="151.60,139.60 151.05,144.85 150.94,145.11"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="153.20,143.92 154.75,144.85 157.20,145.20"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="150.94,145.11 149.40,148.60 146.65,150.85 142.80,151.60"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="142.80,145.20 145.25,144.85 147.00,143.80 147.12,143.60"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="142.80,145.20 157.20,145.20"/>
        <lane id=":n11_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="142.80,148.40 157.20,148.40"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="142.80,148.40 146.44,149.11"/>
    </edge>
    <edge id=":n11_20" function="internal">
        <lane id=":n11_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="147.12,143.60 148.05,142.05 148.40,139.60"/>
    </edge>
    <edge id=":n11_21" function="internal">
        <lane id=":n11_21_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="146.44,149.11 146.65,149.15 149.40,151.40 151.05,155.15 151.60,160.40"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="e_11_12 e_12_11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="153.20,158.40 146.80,158.40"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="e_11_21 e_21_11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="155.20,143.60 155.20,156.40"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="e_11_10 e_10_11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="146.80,141.60 153.20,141.60"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="e_11_01 e_01_11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="144.80,156.40 144.80,143.60"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="142.80,156.40 142.80,158.40 144.80,160.40 146.80,160.40 146.69,159.18 146.36,158.18 145.80,157.40 145.02,156.84 144.02,156.51"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="153.20,160.40 155.20,160.40 157.20,158.40 157.20,156.40 155.98,156.51 154.98,156.84 154.20,157.40 153.64,158.18 153.31,159.18"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="157.20,143.60 157.20,141.60 155.20,139.60 153.20,139.60 153.31,140.82 153.64,141.82 154.20,142.60 154.98,143.16 155.98,143.49"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="146.80,139.60 144.80,139.60 142.80,141.60 142.80,143.60 144.02,143.49 145.02,143.16 145.80,142.60 146.36,141.82 146.69,140.82"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="148.40,307.20 148.05,304.75 147.00,303.00 145.25,301.95 142.80,301.60"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="148.40,307.20 148.40,292.80"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="148.40,307.20 148.95,303.35 150.60,300.60 153.35,298.95 157.20,298.40"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="157.20,301.60 154.75,301.95 153.00,303.00 151.95,304.75 151.60,307.20"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="157.20,301.60 142.80,301.60"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="157.20,301.60 153.35,301.05 150.60,299.40 148.95,296.65 148.40,292.80"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="151.60,292.80 151.95,295.25 153.00,297.00 154.75,298.05 157.20,298.40"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="151.60,292.80 151.60,307.20"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="151.60,292.80 151.05,296.65 149.40,299.40 146.65,301.05 142.80,301.60"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="142.80,298.40 145.25,298.05 147.00,297.00 148.05,295.25 148.40,292.80"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="142.80,298.40 157.20,298.40"/>
    </edge>
    <edge id=":n12_11" function="internal">
        <lane id=":n12_11_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="142.80,298.40 146.65,298.95 149.40,300.60 151.05,303.35 151.60,307.20"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.24" width="2.00" shape="142.80,303.20 142.80,305.20 144.80,307.20 146.80,307.20 146.69,305.98 146.36,304.98 145.80,304.20 145.02,303.64 144.02,303.31"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.24" width="2.00" shape="153.20,307.20 155.20,307.20 157.20,305.20 157.20,303.20 155.98,303.31 154.98,303.64 154.20,304.20 153.64,304.98 153.31,305.98"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.24" width="2.00" shape="157.20,296.80 157.20,294.80 155.20,292.80 153.20,292.80 153.31,294.02 153.64,295.02 154.20,295.80 154.98,296.36 155.98,296.69"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="1.00" length="4.24" width="2.00" shape="146.80,292.80 144.80,292.80 142.80,294.80 142.80,296.80 144.02,296.69 145.02,296.36 145.80,295.80 146.36,295.02 146.69,294.02"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="157.20,451.60 142.80,451.60"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="157.20,451.60 153.35,451.05 153.20,450.96"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="153.20,450.96 150.60,449.40 148.95,446.65 148.40,442.80"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="151.60,442.80 151.95,445.25 153.00,447.00 154.75,448.05 157.20,448.40"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="151.60,442.80 151.05,446.65 149.40,449.40 146.65,451.05 142.80,451.60"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="142.80,448.40 145.25,448.05 147.00,447.00 147.12,446.80"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="142.80,448.40 157.20,448.40"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="147.12,446.80 148.05,445.25 148.40,442.80"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="e_13_23 e_23_13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="155.20,446.80 155.20,453.20"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="e_13_12 e_12_13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="146.80,444.80 153.20,444.80"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="e_13_03 e_03_13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="144.80,453.20 144.80,446.80"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="146.80,453.20 142.80,453.20 142.80,455.20 157.20,455.20 157.20,453.20 153.20,453.20"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="157.20,446.80 157.20,444.80 155.20,442.80 153.20,442.80 153.31,444.02 153.64,445.02 154.20,445.80 154.98,446.36 155.98,446.69"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="146.80,442.80 144.80,442.80 142.80,444.80 142.80,446.80 144.02,446.69 145.02,446.36 145.80,445.80 146.36,445.02 146.69,444.02"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,7.20 294.85,4.75 293.80,3.00 293.60,2.88"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="298.40,7.20 299.15,3.35 301.40,0.60 305.15,-1.05 310.40,-1.60"/>
    </edge>
    <edge id=":n20_6" function="internal">
        <lane id=":n20_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,2.88 292.05,1.95 289.60,1.60"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="310.40,1.60 307.95,1.95 306.20,3.00 305.15,4.75 304.80,7.20"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="310.40,1.60 289.60,1.60"/>
    </edge>
    <edge id=":n20_4" function="internal">
        <lane id=":n20_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="289.60,-1.60 310.40,-1.60"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="289.60,-1.60 294.85,-1.05 298.60,0.60 300.85,3.35 301.60,7.20"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="e_20_21 e_21_20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,5.20 293.60,5.20"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="e_20_30 e_30_20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="308.40,-3.20 308.40,3.20"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="e_20_10 e_10_20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="291.60,3.20 291.60,-3.20"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,3.20 289.60,5.20 291.60,7.20 293.60,7.20 293.49,5.98 293.16,4.98 292.60,4.20 291.82,3.64 290.82,3.31"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,7.20 308.40,7.20 310.40,5.20 310.40,3.20 309.18,3.31 308.18,3.64 307.40,4.20 306.84,4.98 306.51,5.98"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="4.00" shape="306.40,-3.20 310.40,-3.20 310.40,-5.20 289.60,-5.20 289.60,-3.20 293.60,-3.20"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,160.40 294.85,157.95 293.80,156.20 293.60,156.08"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="295.20,160.40 295.20,139.60"/>
        <lane id=":n21_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="298.40,160.40 298.40,139.60"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="298.40,160.40 299.11,155.44"/>
    </edge>
    <edge id=":n21_16" function="internal">
        <lane id=":n21_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,156.08 292.05,155.15 289.60,154.80"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="299.11,155.44 299.15,155.15 301.40,151.40 305.15,149.15 310.40,148.40"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="310.40,154.80 307.95,155.15 306.20,156.20 306.08,156.40"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,154.80 289.60,154.80"/>
        <lane id=":n21_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,151.60 289.60,151.60"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="310.40,151.60 305.44,150.89"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.08,156.40 305.15,157.95 304.80,160.40"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="305.44,150.89 305.15,150.85 301.40,148.60 299.15,144.85 298.40,139.60"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,139.60 305.15,142.05 306.20,143.80 306.40,143.92"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="304.80,139.60 304.80,160.40"/>
        <lane id=":n21_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="301.60,139.60 301.60,160.40"/>
    </edge>
    <edge id=":n21_11" function="internal">
        <lane id=":n21_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="301.60,139.60 300.89,144.56"/>
    </edge>
    <edge id=":n21_20" function="internal">
        <lane id=":n21_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,143.92 307.95,144.85 310.40,145.20"/>
    </edge>
    <edge id=":n21_21" function="internal">
        <lane id=":n21_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="300.89,144.56 300.85,144.85 298.60,148.60 294.85,150.85 289.60,151.60"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="289.60,145.20 292.05,144.85 293.80,143.80 293.92,143.60"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,145.20 310.40,145.20"/>
        <lane id=":n21_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,148.40 310.40,148.40"/>
    </edge>
    <edge id=":n21_15" function="internal">
        <lane id=":n21_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="289.60,148.40 294.56,149.11"/>
    </edge>
    <edge id=":n21_22" function="internal">
        <lane id=":n21_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.92,143.60 294.85,142.05 295.20,139.60"/>
    </edge>
    <edge id=":n21_23" function="internal">
        <lane id=":n21_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="294.56,149.11 294.85,149.15 298.60,151.40 300.85,155.15 301.60,160.40"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="e_21_22 e_22_21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,158.40 293.60,158.40"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="e_21_31 e_31_21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="308.40,143.60 308.40,156.40"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="e_21_20 e_20_21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,141.60 306.40,141.60"/>
    </edge>
    <edge id=":n21_c3" function="crossing" crossingEdges="e_21_11 e_11_21">
        <lane id=":n21_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="291.60,156.40 291.60,143.60"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,156.40 289.60,158.40 291.60,160.40 293.60,160.40 293.49,159.18 293.16,158.18 292.60,157.40 291.82,156.84 290.82,156.51"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,160.40 308.40,160.40 310.40,158.40 310.40,156.40 309.18,156.51 308.18,156.84 307.40,157.40 306.84,158.18 306.51,159.18"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,143.60 310.40,141.60 308.40,139.60 306.40,139.60 306.51,140.82 306.84,141.82 307.40,142.60 308.18,143.16 309.18,143.49"/>
    </edge>
    <edge id=":n21_w3" function="walkingarea">
        <lane id=":n21_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,139.60 291.60,139.60 289.60,141.60 289.60,143.60 290.82,143.49 291.82,143.16 292.60,142.60 293.16,141.82 293.49,140.82"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,307.20 294.85,304.75 293.80,303.00 293.60,302.88"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="295.20,307.20 295.20,292.80"/>
        <lane id=":n22_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="298.40,307.20 298.40,292.80"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="298.40,307.20 299.11,303.56"/>
    </edge>
    <edge id=":n22_14" function="internal">
        <lane id=":n22_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,302.88 292.05,301.95 289.60,301.60"/>
    </edge>
    <edge id=":n22_15" function="internal">
        <lane id=":n22_15_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="299.11,303.56 299.15,303.35 301.40,300.60 305.15,298.95 310.40,298.40"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="310.40,301.60 307.95,301.95 306.20,303.00 306.08,303.20"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":n22_6" function="internal">
        <lane id=":n22_6_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="310.40,301.60 305.15,301.05 304.89,300.94"/>
    </edge>
    <edge id=":n22_16" function="internal">
        <lane id=":n22_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.08,303.20 305.15,304.75 304.80,307.20"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="304.89,300.94 301.40,299.40 299.15,296.65 298.40,292.80"/>
    </edge>
    <edge id=":n22_7" function="internal">
        <lane id=":n22_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,292.80 305.15,295.25 306.20,297.00 306.40,297.12"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="304.80,292.80 304.80,307.20"/>
        <lane id=":n22_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="301.60,292.80 301.60,307.20"/>
    </edge>
    <edge id=":n22_10" function="internal">
        <lane id=":n22_10_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="301.60,292.80 300.89,296.44"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,297.12 307.95,298.05 310.40,298.40"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="300.89,296.44 300.85,296.65 298.60,299.40 294.85,301.05 289.60,301.60"/>
    </edge>
    <edge id=":n22_11" function="internal">
        <lane id=":n22_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="289.60,298.40 292.05,298.05 293.80,297.00 293.92,296.80"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="289.60,298.40 294.85,298.95 295.11,299.06"/>
    </edge>
    <edge id=":n22_20" function="internal">
        <lane id=":n22_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.92,296.80 294.85,295.25 295.20,292.80"/>
    </edge>
    <edge id=":n22_21" function="internal">
        <lane id=":n22_21_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="295.11,299.06 298.60,300.60 300.85,303.35 301.60,307.20"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="e_22_23 e_23_22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,305.20 293.60,305.20"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="e_22_32 e_32_22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="308.40,296.80 308.40,303.20"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="e_22_21 e_21_22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,294.80 306.40,294.80"/>
    </edge>
    <edge id=":n22_c3" function="crossing" crossingEdges="e_22_12 e_12_22">
        <lane id=":n22_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="291.60,303.20 291.60,296.80"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,303.20 289.60,305.20 291.60,307.20 293.60,307.20 293.49,305.98 293.16,304.98 292.60,304.20 291.82,303.64 290.82,303.31"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,307.20 308.40,307.20 310.40,305.20 310.40,303.20 309.18,303.31 308.18,303.64 307.40,304.20 306.84,304.98 306.51,305.98"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,296.80 310.40,294.80 308.40,292.80 306.40,292.80 306.51,294.02 306.84,295.02 307.40,295.80 308.18,296.36 309.18,296.69"/>
    </edge>
    <edge id=":n22_w3" function="walkingarea">
        <lane id=":n22_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,292.80 291.60,292.80 289.60,294.80 289.60,296.80 290.82,296.69 291.82,296.36 292.60,295.80 293.16,295.02 293.49,294.02"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="310.40,451.60 289.60,451.60"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="310.40,451.60 305.15,451.05 301.40,449.40 299.15,446.65 298.40,442.80"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,442.80 305.15,445.25 306.20,447.00 306.40,447.12"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="301.60,442.80 300.85,446.65 298.60,449.40 294.85,451.05 289.60,451.60"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,447.12 307.95,448.05 310.40,448.40"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="289.60,448.40 292.05,448.05 293.80,447.00 294.85,445.25 295.20,442.80"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="289.60,448.40 310.40,448.40"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="e_23_33 e_33_23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="308.40,446.80 308.40,453.20"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="e_23_22 e_22_23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,444.80 306.40,444.80"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="e_23_13 e_13_23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="291.60,453.20 291.60,446.80"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="4.00" shape="293.60,453.20 289.60,453.20 289.60,455.20 310.40,455.20 310.40,453.20 306.40,453.20"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,446.80 310.40,444.80 308.40,442.80 306.40,442.80 306.51,444.02 306.84,445.02 307.40,445.80 308.18,446.36 309.18,446.69"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,442.80 291.60,442.80 289.60,444.80 289.60,446.80 290.82,446.69 291.82,446.36 292.60,445.80 293.16,445.02 293.49,444.02"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="448.40,5.20 448.18,3.62 447.50,2.50 446.38,1.83 444.80,1.60"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="444.80,-1.60 447.78,-1.18 449.90,0.10 451.18,2.22 451.60,5.20"/>
    </edge>
    <edge id=":n30_w0" function="walkingarea">
        <lane id=":n30_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.41" width="2.00" shape="444.80,3.20 444.80,5.20 446.80,5.20 446.74,4.59 446.58,4.09 446.30,3.70 445.91,3.42 445.41,3.26"/>
    </edge>
    <edge id=":n30_w1" function="walkingarea">
        <lane id=":n30_w1_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="2.00" shape="453.20,5.20 455.20,5.20 454.94,1.88 454.14,-0.76 452.76,-2.76 450.76,-4.14 448.12,-4.94 444.80,-5.20 444.80,-3.20 447.37,-2.97 449.47,-2.27 451.10,-1.10 452.27,0.53 452.97,2.63"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="448.40,160.40 448.05,157.95 447.00,156.20 445.25,155.15 442.80,154.80"/>
    </edge>
    <edge id=":n31_1" function="internal">
        <lane id=":n31_1_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="448.40,160.40 448.40,139.60"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="451.60,139.60 451.60,160.40"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="451.60,139.60 451.05,144.85 449.40,148.60 446.65,150.85 442.80,151.60"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="442.80,145.20 445.25,144.85 447.00,143.80 447.12,143.60"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="442.80,148.40 446.65,149.15 449.40,151.40 451.05,155.15 451.60,160.40"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="447.12,143.60 448.05,142.05 448.40,139.60"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="e_31_32 e_32_31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="453.20,158.40 446.80,158.40"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="e_31_30 e_30_31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="446.80,141.60 453.20,141.60"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="e_31_21 e_21_31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="444.80,156.40 444.80,143.60"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="442.80,156.40 442.80,158.40 444.80,160.40 446.80,160.40 446.69,159.18 446.36,158.18 445.80,157.40 445.02,156.84 444.02,156.51"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="4.00" shape="453.20,156.40 453.20,160.40 455.20,160.40 455.20,139.60 453.20,139.60 453.20,143.60"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="446.80,139.60 444.80,139.60 442.80,141.60 442.80,143.60 444.02,143.49 445.02,143.16 445.80,142.60 446.36,141.82 446.69,140.82"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="448.40,307.20 448.05,304.75 447.00,303.00 445.25,301.95 442.80,301.60"/>
    </edge>
    <edge id=":n32_1" function="internal">
        <lane id=":n32_1_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="448.40,307.20 448.40,292.80"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" shape="451.60,292.80 451.60,307.20"/>
    </edge>
    <edge id=":n32_3" function="internal">
        <lane id=":n32_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="451.60,292.80 451.05,296.65 449.40,299.40 446.65,301.05 442.80,301.60"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="442.80,298.40 445.25,298.05 447.00,297.00 447.12,296.80"/>
    </edge>
    <edge id=":n32_5" function="internal">
        <lane id=":n32_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="442.80,298.40 446.65,298.95 449.40,300.60 451.05,303.35 451.60,307.20"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="447.12,296.80 448.05,295.25 448.40,292.80"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="e_32_33 e_33_32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="453.20,305.20 446.80,305.20"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="e_32_31 e_31_32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="446.80,294.80 453.20,294.80"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="e_32_22 e_22_32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="444.80,303.20 444.80,296.80"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="442.80,303.20 442.80,305.20 444.80,307.20 446.80,307.20 446.69,305.98 446.36,304.98 445.80,304.20 445.02,303.64 444.02,303.31"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="453.20,303.20 453.20,307.20 455.20,307.20 455.20,292.80 453.20,292.80 453.20,296.80"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="446.80,292.80 444.80,292.80 442.80,294.80 442.80,296.80 444.02,296.69 445.02,296.36 445.80,295.80 446.36,295.02 446.69,294.02"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="451.60,444.80 451.18,447.78 449.90,449.90 447.78,451.18 444.80,451.60"/>
    </edge>
    <edge id=":n33_1" function="internal">
        <lane id=":n33_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="444.80,448.40 446.38,448.18 447.50,447.50 448.17,446.38 448.40,444.80"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.29" width="2.00" shape="444.80,453.20 444.80,455.20 448.12,454.94 450.76,454.14 452.76,452.76 454.14,450.76 454.94,448.12 455.20,444.80 453.20,444.80 452.97,447.37 452.27,449.47 451.10,451.10 449.47,452.27 447.37,452.97"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.41" width="2.00" shape="446.80,444.80 444.80,444.80 444.80,446.80 445.41,446.74 445.91,446.58 446.30,446.30 446.58,445.91 446.74,445.41"/>
    </edge>

    <edge id="e_00_01" from="n00" to="n01" priority="1">
        <lane id="e_00_01_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="4.20,5.20 4.20,139.60"/>
        <lane id="e_00_01_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="1.60,5.20 1.60,139.60"/>
    </edge>
    <edge id="e_00_10" from="n00" to="n10" priority="1">
        <lane id="e_00_10_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="5.20,-4.20 142.80,-4.20"/>
        <lane id="e_00_10_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="5.20,-1.60 142.80,-1.60"/>
    </edge>
    <edge id="e_01_00" from="n01" to="n00" priority="1">
        <lane id="e_01_00_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="-4.20,139.60 -4.20,5.20"/>
        <lane id="e_01_00_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="-1.60,139.60 -1.60,5.20"/>
    </edge>
    <edge id="e_01_02" from="n01" to="n02" priority="1">
        <lane id="e_01_02_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="4.20,160.40 4.20,292.80"/>
        <lane id="e_01_02_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="1.60,160.40 1.60,292.80"/>
    </edge>
    <edge id="e_01_11" from="n01" to="n11" priority="3">
        <lane id="e_01_11_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="7.20,142.60 142.80,142.60"/>
        <lane id="e_01_11_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" shape="7.20,145.20 142.80,145.20"/>
        <lane id="e_01_11_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" shape="7.20,148.40 142.80,148.40"/>
    </edge>
    <edge id="e_02_01" from="n02" to="n01" priority="1">
        <lane id="e_02_01_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="-4.20,292.80 -4.20,160.40"/>
        <lane id="e_02_01_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="-1.60,292.80 -1.60,160.40"/>
    </edge>
    <edge id="e_02_03" from="n02" to="n03" priority="1">
        <lane id="e_02_03_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="4.20,307.20 4.20,444.80"/>
        <lane id="e_02_03_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="1.60,307.20 1.60,444.80"/>
    </edge>
    <edge id="e_02_12" from="n02" to="n12" priority="2">
        <lane id="e_02_12_0" index="0" allow="pedestrian" speed="11.11" length="135.60" width="2.00" shape="7.20,295.80 142.80,295.80"/>
        <lane id="e_02_12_1" index="1" disallow="pedestrian" speed="11.11" length="135.60" shape="7.20,298.40 142.80,298.40"/>
    </edge>
    <edge id="e_03_02" from="n03" to="n02" priority="1">
        <lane id="e_03_02_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="-4.20,444.80 -4.20,307.20"/>
        <lane id="e_03_02_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="-1.60,444.80 -1.60,307.20"/>
    </edge>
    <edge id="e_03_13" from="n03" to="n13" priority="1">
        <lane id="e_03_13_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="5.20,445.80 142.80,445.80"/>
        <lane id="e_03_13_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="5.20,448.40 142.80,448.40"/>
    </edge>
    <edge id="e_10_00" from="n10" to="n00" priority="1">
        <lane id="e_10_00_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="142.80,4.20 5.20,4.20"/>
        <lane id="e_10_00_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="142.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="e_10_11" from="n10" to="n11" priority="1">
        <lane id="e_10_11_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="154.20,7.20 154.20,139.60"/>
        <lane id="e_10_11_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="151.60,7.20 151.60,139.60"/>
    </edge>
    <edge id="e_10_20" from="n10" to="n20" priority="1">
        <lane id="e_10_20_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="157.20,-4.20 289.60,-4.20"/>
        <lane id="e_10_20_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="157.20,-1.60 289.60,-1.60"/>
    </edge>
    <edge id="e_11_01" from="n11" to="n01" priority="3">
        <lane id="e_11_01_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="142.80,157.40 7.20,157.40"/>
        <lane id="e_11_01_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" shape="142.80,154.80 7.20,154.80"/>
        <lane id="e_11_01_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" shape="142.80,151.60 7.20,151.60"/>
    </edge>
    <edge id="e_11_10" from="n11" to="n10" priority="1">
        <lane id="e_11_10_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="145.80,139.60 145.80,7.20"/>
        <lane id="e_11_10_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="148.40,139.60 148.40,7.20"/>
    </edge>
    <edge id="e_11_12" from="n11" to="n12" priority="1">
        <lane id="e_11_12_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="154.20,160.40 154.20,292.80"/>
        <lane id="e_11_12_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="151.60,160.40 151.60,292.80"/>
    </edge>
    <edge id="e_11_21" from="n11" to="n21" priority="3">
        <lane id="e_11_21_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="157.20,142.60 289.60,142.60"/>
        <lane id="e_11_21_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="157.20,145.20 289.60,145.20"/>
        <lane id="e_11_21_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="157.20,148.40 289.60,148.40"/>
    </edge>
    <edge id="e_12_02" from="n12" to="n02" priority="2">
        <lane id="e_12_02_0" index="0" allow="pedestrian" speed="11.11" length="135.60" width="2.00" shape="142.80,304.20 7.20,304.20"/>
        <lane id="e_12_02_1" index="1" disallow="pedestrian" speed="11.11" length="135.60" shape="142.80,301.60 7.20,301.60"/>
    </edge>
    <edge id="e_12_11" from="n12" to="n11" priority="1">
        <lane id="e_12_11_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="145.80,292.80 145.80,160.40"/>
        <lane id="e_12_11_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="148.40,292.80 148.40,160.40"/>
    </edge>
    <edge id="e_12_13" from="n12" to="n13" priority="1">
        <lane id="e_12_13_0" index="0" allow="pedestrian" speed="11.11" length="135.60" width="2.00" shape="154.20,307.20 154.20,442.80"/>
        <lane id="e_12_13_1" index="1" disallow="pedestrian" speed="11.11" length="135.60" shape="151.60,307.20 151.60,442.80"/>
    </edge>
    <edge id="e_12_22" from="n12" to="n22" priority="2">
        <lane id="e_12_22_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="157.20,295.80 289.60,295.80"/>
        <lane id="e_12_22_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="157.20,298.40 289.60,298.40"/>
    </edge>
    <edge id="e_13_03" from="n13" to="n03" priority="1">
        <lane id="e_13_03_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="142.80,454.20 5.20,454.20"/>
        <lane id="e_13_03_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="142.80,451.60 5.20,451.60"/>
    </edge>
    <edge id="e_13_12" from="n13" to="n12" priority="1">
        <lane id="e_13_12_0" index="0" allow="pedestrian" speed="11.11" length="135.60" width="2.00" shape="145.80,442.80 145.80,307.20"/>
        <lane id="e_13_12_1" index="1" disallow="pedestrian" speed="11.11" length="135.60" shape="148.40,442.80 148.40,307.20"/>
    </edge>
    <edge id="e_13_23" from="n13" to="n23" priority="1">
        <lane id="e_13_23_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="157.20,445.80 289.60,445.80"/>
        <lane id="e_13_23_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="157.20,448.40 289.60,448.40"/>
    </edge>
    <edge id="e_20_10" from="n20" to="n10" priority="1">
        <lane id="e_20_10_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="289.60,4.20 157.20,4.20"/>
        <lane id="e_20_10_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="289.60,1.60 157.20,1.60"/>
    </edge>
    <edge id="e_20_21" from="n20" to="n21" priority="3">
        <lane id="e_20_21_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="307.40,7.20 307.40,139.60"/>
        <lane id="e_20_21_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="304.80,7.20 304.80,139.60"/>
        <lane id="e_20_21_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="301.60,7.20 301.60,139.60"/>
    </edge>
    <edge id="e_20_30" from="n20" to="n30" priority="1">
        <lane id="e_20_30_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="310.40,-4.20 444.80,-4.20"/>
        <lane id="e_20_30_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="310.40,-1.60 444.80,-1.60"/>
    </edge>
    <edge id="e_21_11" from="n21" to="n11" priority="3">
        <lane id="e_21_11_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="289.60,157.40 157.20,157.40"/>
        <lane id="e_21_11_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="289.60,154.80 157.20,154.80"/>
        <lane id="e_21_11_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="289.60,151.60 157.20,151.60"/>
    </edge>
    <edge id="e_21_20" from="n21" to="n20" priority="3">
        <lane id="e_21_20_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="292.60,139.60 292.60,7.20"/>
        <lane id="e_21_20_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="295.20,139.60 295.20,7.20"/>
        <lane id="e_21_20_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="298.40,139.60 298.40,7.20"/>
    </edge>
    <edge id="e_21_22" from="n21" to="n22" priority="3">
        <lane id="e_21_22_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="307.40,160.40 307.40,292.80"/>
        <lane id="e_21_22_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="304.80,160.40 304.80,292.80"/>
        <lane id="e_21_22_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="301.60,160.40 301.60,292.80"/>
    </edge>
    <edge id="e_21_31" from="n21" to="n31" priority="3">
        <lane id="e_21_31_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="310.40,142.60 442.80,142.60"/>
        <lane id="e_21_31_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="310.40,145.20 442.80,145.20"/>
        <lane id="e_21_31_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="310.40,148.40 442.80,148.40"/>
    </edge>
    <edge id="e_22_12" from="n22" to="n12" priority="2">
        <lane id="e_22_12_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="289.60,304.20 157.20,304.20"/>
        <lane id="e_22_12_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="289.60,301.60 157.20,301.60"/>
    </edge>
    <edge id="e_22_21" from="n22" to="n21" priority="3">
        <lane id="e_22_21_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="292.60,292.80 292.60,160.40"/>
        <lane id="e_22_21_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="295.20,292.80 295.20,160.40"/>
        <lane id="e_22_21_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="298.40,292.80 298.40,160.40"/>
    </edge>
    <edge id="e_22_23" from="n22" to="n23" priority="3">
        <lane id="e_22_23_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="307.40,307.20 307.40,442.80"/>
        <lane id="e_22_23_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" shape="304.80,307.20 304.80,442.80"/>
        <lane id="e_22_23_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" shape="301.60,307.20 301.60,442.80"/>
    </edge>
    <edge id="e_22_32" from="n22" to="n32" priority="2">
        <lane id="e_22_32_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="310.40,295.80 442.80,295.80"/>
        <lane id="e_22_32_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="310.40,298.40 442.80,298.40"/>
    </edge>
    <edge id="e_23_13" from="n23" to="n13" priority="1">
        <lane id="e_23_13_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="289.60,454.20 157.20,454.20"/>
        <lane id="e_23_13_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="289.60,451.60 157.20,451.60"/>
    </edge>
    <edge id="e_23_22" from="n23" to="n22" priority="3">
        <lane id="e_23_22_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="292.60,442.80 292.60,307.20"/>
        <lane id="e_23_22_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" shape="295.20,442.80 295.20,307.20"/>
        <lane id="e_23_22_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" shape="298.40,442.80 298.40,307.20"/>
    </edge>
    <edge id="e_23_33" from="n23" to="n33" priority="1">
        <lane id="e_23_33_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="310.40,445.80 444.80,445.80"/>
        <lane id="e_23_33_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="310.40,448.40 444.80,448.40"/>
    </edge>
    <edge id="e_30_20" from="n30" to="n20" priority="1">
        <lane id="e_30_20_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="444.80,4.20 310.40,4.20"/>
        <lane id="e_30_20_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="444.80,1.60 310.40,1.60"/>
    </edge>
    <edge id="e_30_31" from="n30" to="n31" priority="1">
        <lane id="e_30_31_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="454.20,5.20 454.20,139.60"/>
        <lane id="e_30_31_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="451.60,5.20 451.60,139.60"/>
    </edge>
    <edge id="e_31_21" from="n31" to="n21" priority="3">
        <lane id="e_31_21_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="442.80,157.40 310.40,157.40"/>
        <lane id="e_31_21_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" shape="442.80,154.80 310.40,154.80"/>
        <lane id="e_31_21_2" index="2" disallow="pedestrian" speed="13.89" length="132.40" shape="442.80,151.60 310.40,151.60"/>
    </edge>
    <edge id="e_31_30" from="n31" to="n30" priority="1">
        <lane id="e_31_30_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="445.80,139.60 445.80,5.20"/>
        <lane id="e_31_30_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="448.40,139.60 448.40,5.20"/>
    </edge>
    <edge id="e_31_32" from="n31" to="n32" priority="1">
        <lane id="e_31_32_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="454.20,160.40 454.20,292.80"/>
        <lane id="e_31_32_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="451.60,160.40 451.60,292.80"/>
    </edge>
    <edge id="e_32_22" from="n32" to="n22" priority="2">
        <lane id="e_32_22_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="442.80,304.20 310.40,304.20"/>
        <lane id="e_32_22_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="442.80,301.60 310.40,301.60"/>
    </edge>
    <edge id="e_32_31" from="n32" to="n31" priority="1">
        <lane id="e_32_31_0" index="0" allow="pedestrian" speed="11.11" length="132.40" width="2.00" shape="445.80,292.80 445.80,160.40"/>
        <lane id="e_32_31_1" index="1" disallow="pedestrian" speed="11.11" length="132.40" shape="448.40,292.80 448.40,160.40"/>
    </edge>
    <edge id="e_32_33" from="n32" to="n33" priority="1">
        <lane id="e_32_33_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="454.20,307.20 454.20,444.80"/>
        <lane id="e_32_33_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="451.60,307.20 451.60,444.80"/>
    </edge>
    <edge id="e_33_23" from="n33" to="n23" priority="1">
        <lane id="e_33_23_0" index="0" allow="pedestrian" speed="11.11" length="134.40" width="2.00" shape="444.80,454.20 310.40,454.20"/>
        <lane id="e_33_23_1" index="1" disallow="pedestrian" speed="11.11" length="134.40" shape="444.80,451.60 310.40,451.60"/>
    </edge>
    <edge id="e_33_32" from="n33" to="n32" priority="1">
        <lane id="e_33_32_0" index="0" allow="pedestrian" speed="11.11" length="137.60" width="2.00" shape="445.80,444.80 445.80,307.20"/>
        <lane id="e_33_32_1" index="1" disallow="pedestrian" speed="11.11" length="137.60" shape="448.40,444.80 448.40,307.20"/>
    </edge>

    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="n00" type="priority" x="0.00" y="0.00" incLanes="e_01_00_0 e_01_00_1 e_10_00_0 e_10_00_1" intLanes=":n00_0_0 :n00_1_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n01" type="priority_stop" x="0.00" y="150.00" incLanes="e_02_01_0 e_02_01_1 e_11_01_0 e_11_01_1 e_11_01_2 e_00_01_0 e_00_01_1 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_1_0 :n01_6_0 :n01_3_0 :n01_4_0 :n01_5_0 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-5.20,160.40 5.20,160.40 5.42,159.29 5.70,158.90 6.09,158.62 6.59,158.46 7.20,158.40 7.20,141.60 6.09,141.38 5.70,141.10 5.42,140.71 5.26,140.21 5.20,139.60 -5.20,139.60">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010101000" foes="011101000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="n02" type="priority_stop" x="0.00" y="300.00" incLanes="e_03_02_0 e_03_02_1 e_12_02_0 e_12_02_1 e_01_02_0 e_01_02_1 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_1_0 :n02_6_0 :n02_3_0 :n02_4_0 :n02_5_0 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-5.20,307.20 5.20,307.20 5.42,306.09 5.70,305.70 6.09,305.42 6.59,305.26 7.20,305.20 7.20,294.80 6.09,294.58 5.70,294.30 5.42,293.91 5.26,293.41 5.20,292.80 -5.20,292.80">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="n03" type="priority" x="0.00" y="450.00" incLanes="e_13_03_0 e_13_03_1 e_02_03_0 e_02_03_1" intLanes=":n03_0_0 :n03_1_0" shape="5.20,455.20 5.20,444.80 -5.20,444.80 -4.91,447.98 -4.04,450.58 -2.60,452.60 -0.58,454.04 2.02,454.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n10" type="priority_stop" x="150.00" y="0.00" incLanes="e_11_10_0 e_11_10_1 e_20_10_0 e_20_10_1 e_00_10_0 e_00_10_1 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_0_0 :n10_1_0 :n10_6_0 :n10_3_0 :n10_4_0 :n10_7_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="144.80,7.20 155.20,7.20 155.42,6.09 155.70,5.70 156.09,5.42 156.59,5.26 157.20,5.20 157.20,-5.20 142.80,-5.20 142.80,5.20 143.91,5.42 144.30,5.70 144.58,6.09 144.74,6.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n11" type="traffic_light" x="150.00" y="150.00" incLanes="e_12_11_0 e_12_11_1 e_21_11_0 e_21_11_1 e_21_11_2 e_10_11_0 e_10_11_1 e_01_11_0 e_01_11_1 e_01_11_2 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_14_0 :n11_1_0 :n11_15_0 :n11_16_0 :n11_4_0 :n11_4_1 :n11_17_0 :n11_18_0 :n11_8_0 :n11_19_0 :n11_20_0 :n11_11_0 :n11_11_1 :n11_21_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="144.80,160.40 155.20,160.40 155.42,159.29 155.70,158.90 156.09,158.62 156.59,158.46 157.20,158.40 157.20,141.60 156.09,141.38 155.70,141.10 155.42,140.71 155.26,140.21 155.20,139.60 144.80,139.60 144.58,140.71 144.30,141.10 143.91,141.38 143.41,141.54 142.80,141.60 142.80,158.40 143.91,158.62 144.30,158.90 144.58,159.29 144.74,159.79">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000001000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000101" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000100" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001010000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="n12" type="allway_stop" x="150.00" y="300.00" incLanes="e_13_12_0 e_13_12_1 e_22_12_0 e_22_12_1 e_11_12_0 e_11_12_1 e_02_12_0 e_02_12_1" intLanes=":n12_0_0 :n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_8_0 :n12_9_0 :n12_10_0 :n12_11_0" shape="144.80,307.20 155.20,307.20 155.42,306.09 155.70,305.70 156.09,305.42 156.59,305.26 157.20,305.20 157.20,294.80 156.09,294.58 155.70,294.30 155.42,293.91 155.26,293.41 155.20,292.80 144.80,292.80 144.58,293.91 144.30,294.30 143.91,294.58 143.41,294.74 142.80,294.80 142.80,305.20 143.91,305.42 144.30,305.70 144.58,306.09 144.74,306.59">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n13" type="priority_stop" x="150.00" y="450.00" incLanes="e_23_13_0 e_23_13_1 e_12_13_0 e_12_13_1 e_03_13_0 e_03_13_1 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_0_0 :n13_6_0 :n13_2_0 :n13_3_0 :n13_7_0 :n13_5_0 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="157.20,455.20 157.20,444.80 156.09,444.58 155.70,444.30 155.42,443.91 155.26,443.41 155.20,442.80 144.80,442.80 144.58,443.91 144.30,444.30 143.91,444.58 143.41,444.74 142.80,444.80 142.80,455.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="n20" type="priority_stop" x="300.00" y="0.00" incLanes="e_21_20_0 e_21_20_1 e_21_20_2 e_30_20_0 e_30_20_1 e_10_20_0 e_10_20_1 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_6_0 :n20_1_0 :n20_2_0 :n20_3_0 :n20_4_0 :n20_5_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="291.60,7.20 308.40,7.20 308.62,6.09 308.90,5.70 309.29,5.42 309.79,5.26 310.40,5.20 310.40,-5.20 289.60,-5.20 289.60,5.20 290.71,5.42 291.10,5.70 291.38,6.09 291.54,6.59">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010000000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011000000" cont="0"/>
        <request index="3" response="000000011" foes="110100011" cont="0"/>
        <request index="4" response="000000010" foes="110000010" cont="0"/>
        <request index="5" response="001001010" foes="101001010" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="300.00" y="150.00" incLanes="e_22_21_0 e_22_21_1 e_22_21_2 e_31_21_0 e_31_21_1 e_31_21_2 e_20_21_0 e_20_21_1 e_20_21_2 e_11_21_0 e_11_21_1 e_11_21_2 :n21_w1_0 :n21_w2_0 :n21_w3_0 :n21_w0_0" intLanes=":n21_16_0 :n21_1_0 :n21_1_1 :n21_17_0 :n21_18_0 :n21_5_0 :n21_5_1 :n21_19_0 :n21_20_0 :n21_9_0 :n21_9_1 :n21_21_0 :n21_22_0 :n21_13_0 :n21_13_1 :n21_23_0 :n21_c0_0 :n21_c1_0 :n21_c2_0 :n21_c3_0" shape="291.60,160.40 308.40,160.40 308.62,159.29 308.90,158.90 309.29,158.62 309.79,158.46 310.40,158.40 310.40,141.60 309.29,141.38 308.90,141.10 308.62,140.71 308.46,140.21 308.40,139.60 291.60,139.60 291.38,140.71 291.10,141.10 290.71,141.38 290.21,141.54 289.60,141.60 289.60,158.40 290.71,158.62 291.10,158.90 291.38,159.29 291.54,159.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="n22" type="traffic_light" x="300.00" y="300.00" incLanes="e_23_22_0 e_23_22_1 e_23_22_2 e_32_22_0 e_32_22_1 e_21_22_0 e_21_22_1 e_21_22_2 e_12_22_0 e_12_22_1 :n22_w1_0 :n22_w2_0 :n22_w3_0 :n22_w0_0" intLanes=":n22_14_0 :n22_1_0 :n22_1_1 :n22_15_0 :n22_16_0 :n22_5_0 :n22_17_0 :n22_18_0 :n22_8_0 :n22_8_1 :n22_19_0 :n22_20_0 :n22_12_0 :n22_21_0 :n22_c0_0 :n22_c1_0 :n22_c2_0 :n22_c3_0" shape="291.60,307.20 308.40,307.20 308.62,306.09 308.90,305.70 309.29,305.42 309.79,305.26 310.40,305.20 310.40,294.80 309.29,294.58 308.90,294.30 308.62,293.91 308.46,293.41 308.40,292.80 291.60,292.80 291.38,293.91 291.10,294.30 290.71,294.58 290.21,294.74 289.60,294.80 289.60,305.20 290.71,305.42 291.10,305.70 291.38,306.09 291.54,306.59">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100001000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110100001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010110000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001010000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="n23" type="priority_stop" x="300.00" y="450.00" incLanes="e_33_23_0 e_33_23_1 e_22_23_0 e_22_23_1 e_22_23_2 e_13_23_0 e_13_23_1 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_1_0 :n23_6_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="310.40,455.20 310.40,444.80 309.29,444.58 308.90,444.30 308.62,443.91 308.46,443.41 308.40,442.80 291.60,442.80 291.38,443.91 291.10,444.30 290.71,444.58 290.21,444.74 289.60,444.80 289.60,455.20">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010101000" foes="011101000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="450.00" y="0.00" incLanes="e_31_30_0 e_31_30_1 e_20_30_0 e_20_30_1" intLanes=":n30_0_0 :n30_1_0" shape="444.80,5.20 455.20,5.20 454.91,2.02 454.04,-0.58 452.60,-2.60 450.58,-4.04 447.98,-4.91 444.80,-5.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n31" type="priority_stop" x="450.00" y="150.00" incLanes="e_32_31_0 e_32_31_1 e_30_31_0 e_30_31_1 e_21_31_0 e_21_31_1 e_21_31_2 :n31_w1_0 :n31_w2_0 :n31_w0_0" intLanes=":n31_0_0 :n31_1_0 :n31_2_0 :n31_3_0 :n31_6_0 :n31_5_0 :n31_c0_0 :n31_c1_0 :n31_c2_0" shape="444.80,160.40 455.20,160.40 455.20,139.60 444.80,139.60 444.58,140.71 444.30,141.10 443.91,141.38 443.41,141.54 442.80,141.60 442.80,158.40 443.91,158.62 444.30,158.90 444.58,159.29 444.74,159.79">
        <request index="0" response="100000000" foes="101000000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100010" foes="110100010" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n32" type="priority_stop" x="450.00" y="300.00" incLanes="e_33_32_0 e_33_32_1 e_31_32_0 e_31_32_1 e_22_32_0 e_22_32_1 :n32_w1_0 :n32_w2_0 :n32_w0_0" intLanes=":n32_0_0 :n32_1_0 :n32_2_0 :n32_3_0 :n32_6_0 :n32_5_0 :n32_c0_0 :n32_c1_0 :n32_c2_0" shape="444.80,307.20 455.20,307.20 455.20,292.80 444.80,292.80 444.58,293.91 444.30,294.30 443.91,294.58 443.41,294.74 442.80,294.80 442.80,305.20 443.91,305.42 444.30,305.70 444.58,306.09 444.74,306.59">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n33" type="priority" x="450.00" y="450.00" incLanes="e_32_33_0 e_32_33_1 e_23_33_0 e_23_33_1" intLanes=":n33_0_0 :n33_1_0" shape="455.20,444.80 444.80,444.80 444.80,455.20 447.98,454.91 450.58,454.04 452.60,452.60 454.04,450.58 454.91,447.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":n01_6_0" type="internal" x="2.88" y="156.40" incLanes=":n01_2_0" intLanes=":n01_5_0 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n02_6_0" type="internal" x="2.88" y="303.20" incLanes=":n02_2_0" intLanes=":n02_5_0 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n10_6_0" type="internal" x="152.88" y="3.20" incLanes=":n10_2_0" intLanes=":n10_5_0 :n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_7_0" type="internal" x="146.80" y="-0.96" incLanes=":n10_5_0 e_20_10_1" intLanes=":n10_1_0 :n10_2_0 :n10_3_0 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_14_0" type="internal" x="146.80" y="156.08" incLanes=":n11_0_0" intLanes=":n11_4_0 :n11_4_1 :n11_9_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_15_0" type="internal" x="149.06" y="154.89" incLanes=":n11_2_0 e_10_11_1" intLanes=":n11_4_0 :n11_4_1 :n11_6_0 :n11_7_0 :n11_8_0 :n11_11_0 :n11_11_1 :n11_13_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_16_0" type="internal" x="152.88" y="156.40" incLanes=":n11_3_0" intLanes=":n11_8_0 :n11_13_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_17_0" type="internal" x="153.56" y="150.89" incLanes=":n11_6_0 e_01_11_1 e_01_11_2" intLanes=":n11_1_0 :n11_2_0 :n11_8_0 :n11_9_0 :n11_10_0 :n11_11_0 :n11_11_1 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_18_0" type="internal" x="153.20" y="143.92" incLanes=":n11_7_0" intLanes=":n11_2_0 :n11_11_0 :n11_11_1 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_19_0" type="internal" x="150.94" y="145.11" incLanes=":n11_9_0 e_12_11_1" intLanes=":n11_0_0 :n11_1_0 :n11_4_0 :n11_4_1 :n11_6_0 :n11_11_0 :n11_11_1 :n11_13_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_20_0" type="internal" x="147.12" y="143.60" incLanes=":n11_10_0" intLanes=":n11_1_0 :n11_6_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_21_0" type="internal" x="146.44" y="149.11" incLanes=":n11_13_0 e_21_11_1 e_21_11_2" intLanes=":n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_4_1 :n11_8_0 :n11_9_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n13_6_0" type="internal" x="153.20" y="450.96" incLanes=":n13_1_0 e_03_13_1" intLanes=":n13_3_0 :n13_4_0 :n13_5_0 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_7_0" type="internal" x="147.12" y="446.80" incLanes=":n13_4_0" intLanes=":n13_1_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n20_6_0" type="internal" x="293.60" y="2.88" incLanes=":n20_0_0" intLanes=":n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_16_0" type="internal" x="293.60" y="156.08" incLanes=":n21_0_0" intLanes=":n21_5_0 :n21_5_1 :n21_11_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n21_17_0" type="internal" x="299.11" y="155.44" incLanes=":n21_3_0 e_20_21_1 e_20_21_2" intLanes=":n21_5_0 :n21_5_1 :n21_7_0 :n21_8_0 :n21_9_0 :n21_9_1 :n21_13_0 :n21_13_1 :n21_15_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_18_0" type="internal" x="306.08" y="156.40" incLanes=":n21_4_0" intLanes=":n21_9_0 :n21_9_1 :n21_15_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_19_0" type="internal" x="305.44" y="150.89" incLanes=":n21_7_0 e_11_21_1 e_11_21_2" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_9_0 :n21_9_1 :n21_11_0 :n21_12_0 :n21_13_0 :n21_13_1 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_20_0" type="internal" x="306.40" y="143.92" incLanes=":n21_8_0" intLanes=":n21_3_0 :n21_13_0 :n21_13_1 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_21_0" type="internal" x="300.89" y="144.56" incLanes=":n21_11_0 e_22_21_1 e_22_21_2" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_5_0 :n21_5_1 :n21_7_0 :n21_13_0 :n21_13_1 :n21_15_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_22_0" type="internal" x="293.92" y="143.60" incLanes=":n21_12_0" intLanes=":n21_1_0 :n21_1_1 :n21_7_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_23_0" type="internal" x="294.56" y="149.11" incLanes=":n21_15_0 e_31_21_1 e_31_21_2" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_9_0 :n21_9_1 :n21_11_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n22_14_0" type="internal" x="293.60" y="302.88" incLanes=":n22_0_0" intLanes=":n22_5_0 :n22_10_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n22_15_0" type="internal" x="299.11" y="303.56" incLanes=":n22_3_0 e_21_22_1 e_21_22_2" intLanes=":n22_5_0 :n22_6_0 :n22_7_0 :n22_8_0 :n22_8_1 :n22_12_0 :n22_13_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_16_0" type="internal" x="306.08" y="303.20" incLanes=":n22_4_0" intLanes=":n22_8_0 :n22_8_1 :n22_13_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_17_0" type="internal" x="304.89" y="300.94" incLanes=":n22_6_0 e_12_22_1" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_8_0 :n22_8_1 :n22_10_0 :n22_11_0 :n22_12_0 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_18_0" type="internal" x="306.40" y="297.12" incLanes=":n22_7_0" intLanes=":n22_3_0 :n22_12_0 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_19_0" type="internal" x="300.89" y="296.44" incLanes=":n22_10_0 e_23_22_1 e_23_22_2" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_5_0 :n22_6_0 :n22_12_0 :n22_13_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_20_0" type="internal" x="293.92" y="296.80" incLanes=":n22_11_0" intLanes=":n22_1_0 :n22_1_1 :n22_6_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_21_0" type="internal" x="295.11" y="299.06" incLanes=":n22_13_0 e_32_22_1" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_4_0 :n22_5_0 :n22_8_0 :n22_8_1 :n22_10_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n23_6_0" type="internal" x="306.40" y="447.12" incLanes=":n23_2_0" intLanes=":n23_5_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n31_6_0" type="internal" x="447.12" y="143.60" incLanes=":n31_4_0" intLanes=":n31_1_0 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n32_6_0" type="internal" x="447.12" y="296.80" incLanes=":n32_4_0" intLanes=":n32_1_0 :n32_c1_0 :n32_c2_0"/>

    <connection from="e_00_01" to="e_01_11" fromLane="1" toLane="1" via=":n01_4_0" dir="r" state="s"/>
    <connection from="e_00_01" to="e_01_02" fromLane="1" toLane="1" via=":n01_5_0" dir="s" state="s"/>
    <connection from="e_00_10" to="e_10_20" fromLane="1" toLane="1" via=":n10_4_0" dir="s" state="M"/>
    <connection from="e_00_10" to="e_10_11" fromLane="1" toLane="1" via=":n10_5_0" dir="l" state="s"/>
    <connection from="e_01_00" to="e_00_10" fromLane="1" toLane="1" via=":n00_0_0" dir="l" state="M"/>
    <connection from="e_01_02" to="e_02_12" fromLane="1" toLane="1" via=":n02_4_0" dir="r" state="s"/>
    <connection from="e_01_02" to="e_02_03" fromLane="1" toLane="1" via=":n02_5_0" dir="s" state="s"/>
    <connection from="e_01_11" to="e_11_10" fromLane="1" toLane="1" via=":n11_10_0" tl="n11" linkIndex="10" dir="r" state="o"/>
    <connection from="e_01_11" to="e_11_21" fromLane="1" toLane="1" via=":n11_11_0" tl="n11" linkIndex="11" dir="s" state="o"/>
    <connection from="e_01_11" to="e_11_21" fromLane="2" toLane="2" via=":n11_11_1" tl="n11" linkIndex="12" dir="s" state="o"/>
    <connection from="e_01_11" to="e_11_12" fromLane="2" toLane="1" via=":n11_13_0" tl="n11" linkIndex="13" dir="l" state="o"/>
    <connection from="e_02_01" to="e_01_00" fromLane="1" toLane="1" via=":n01_0_0" dir="s" state="s"/>
    <connection from="e_02_01" to="e_01_11" fromLane="1" toLane="2" via=":n01_1_0" dir="l" state="s"/>
    <connection from="e_02_03" to="e_03_13" fromLane="1" toLane="1" via=":n03_1_0" dir="r" state="M"/>
    <connection from="e_02_12" to="e_12_11" fromLane="1" toLane="1" via=":n12_9_0" dir="r" state="w"/>
    <connection from="e_02_12" to="e_12_22" fromLane="1" toLane="1" via=":n12_10_0" dir="s" state="w"/>
    <connection from="e_02_12" to="e_12_13" fromLane="1" toLane="1" via=":n12_11_0" dir="l" state="w"/>
    <connection from="e_03_02" to="e_02_01" fromLane="1" toLane="1" via=":n02_0_0" dir="s" state="s"/>
    <connection from="e_03_02" to="e_02_12" fromLane="1" toLane="1" via=":n02_1_0" dir="l" state="s"/>
    <connection from="e_03_13" to="e_13_12" fromLane="1" toLane="1" via=":n13_4_0" dir="r" state="s"/>
    <connection from="e_03_13" to="e_13_23" fromLane="1" toLane="1" via=":n13_5_0" dir="s" state="M"/>
    <connection from="e_10_00" to="e_00_01" fromLane="1" toLane="1" via=":n00_1_0" dir="r" state="M"/>
    <connection from="e_10_11" to="e_11_21" fromLane="1" toLane="1" via=":n11_7_0" tl="n11" linkIndex="7" dir="r" state="o"/>
    <connection from="e_10_11" to="e_11_12" fromLane="1" toLane="1" via=":n11_8_0" tl="n11" linkIndex="8" dir="s" state="o"/>
    <connection from="e_10_11" to="e_11_01" fromLane="1" toLane="2" via=":n11_9_0" tl="n11" linkIndex="9" dir="l" state="o"/>
    <connection from="e_10_20" to="e_20_30" fromLane="1" toLane="1" via=":n20_4_0" dir="s" state="s"/>
    <connection from="e_10_20" to="e_20_21" fromLane="1" toLane="2" via=":n20_5_0" dir="l" state="s"/>
    <connection from="e_11_01" to="e_01_02" fromLane="1" toLane="1" via=":n01_2_0" dir="r" state="s"/>
    <connection from="e_11_01" to="e_01_00" fromLane="2" toLane="1" via=":n01_3_0" dir="l" state="s"/>
    <connection from="e_11_10" to="e_10_00" fromLane="1" toLane="1" via=":n10_0_0" dir="r" state="s"/>
    <connection from="e_11_10" to="e_10_20" fromLane="1" toLane="1" via=":n10_1_0" dir="l" state="s"/>
    <connection from="e_11_12" to="e_12_22" fromLane="1" toLane="1" via=":n12_6_0" dir="r" state="w"/>
    <connection from="e_11_12" to="e_12_13" fromLane="1" toLane="1" via=":n12_7_0" dir="s" state="w"/>
    <connection from="e_11_12" to="e_12_02" fromLane="1" toLane="1" via=":n12_8_0" dir="l" state="w"/>
    <connection from="e_11_21" to="e_21_20" fromLane="1" toLane="1" via=":n21_12_0" tl="n21" linkIndex="12" dir="r" state="o"/>
    <connection from="e_11_21" to="e_21_31" fromLane="1" toLane="1" via=":n21_13_0" tl="n21" linkIndex="13" dir="s" state="o"/>
    <connection from="e_11_21" to="e_21_31" fromLane="2" toLane="2" via=":n21_13_1" tl="n21" linkIndex="14" dir="s" state="o"/>
    <connection from="e_11_21" to="e_21_22" fromLane="2" toLane="2" via=":n21_15_0" tl="n21" linkIndex="15" dir="l" state="o"/>
    <connection from="e_12_02" to="e_02_03" fromLane="1" toLane="1" via=":n02_2_0" dir="r" state="s"/>
    <connection from="e_12_02" to="e_02_01" fromLane="1" toLane="1" via=":n02_3_0" dir="l" state="s"/>
    <connection from="e_12_11" to="e_11_01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="e_12_11" to="e_11_10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="e_12_11" to="e_11_21" fromLane="1" toLane="2" via=":n11_2_0" tl="n11" linkIndex="2" dir="l" state="o"/>
    <connection from="e_12_13" to="e_13_23" fromLane="1" toLane="1" via=":n13_2_0" dir="r" state="s"/>
    <connection from="e_12_13" to="e_13_03" fromLane="1" toLane="1" via=":n13_3_0" dir="l" state="s"/>
    <connection from="e_12_22" to="e_22_21" fromLane="1" toLane="1" via=":n22_11_0" tl="n22" linkIndex="11" dir="r" state="o"/>
    <connection from="e_12_22" to="e_22_32" fromLane="1" toLane="1" via=":n22_12_0" tl="n22" linkIndex="12" dir="s" state="o"/>
    <connection from="e_12_22" to="e_22_23" fromLane="1" toLane="2" via=":n22_13_0" tl="n22" linkIndex="13" dir="l" state="o"/>
    <connection from="e_13_03" to="e_03_02" fromLane="1" toLane="1" via=":n03_0_0" dir="l" state="M"/>
    <connection from="e_13_12" to="e_12_02" fromLane="1" toLane="1" via=":n12_0_0" dir="r" state="w"/>
    <connection from="e_13_12" to="e_12_11" fromLane="1" toLane="1" via=":n12_1_0" dir="s" state="w"/>
    <connection from="e_13_12" to="e_12_22" fromLane="1" toLane="1" via=":n12_2_0" dir="l" state="w"/>
    <connection from="e_13_23" to="e_23_22" fromLane="1" toLane="1" via=":n23_4_0" dir="r" state="s"/>
    <connection from="e_13_23" to="e_23_33" fromLane="1" toLane="1" via=":n23_5_0" dir="s" state="s"/>
    <connection from="e_20_10" to="e_10_11" fromLane="1" toLane="1" via=":n10_2_0" dir="r" state="s"/>
    <connection from="e_20_10" to="e_10_00" fromLane="1" toLane="1" via=":n10_3_0" dir="s" state="M"/>
    <connection from="e_20_21" to="e_21_31" fromLane="1" toLane="1" via=":n21_8_0" tl="n21" linkIndex="8" dir="r" state="o"/>
    <connection from="e_20_21" to="e_21_22" fromLane="1" toLane="1" via=":n21_9_0" tl="n21" linkIndex="9" dir="s" state="o"/>
    <connection from="e_20_21" to="e_21_22" fromLane="2" toLane="2" via=":n21_9_1" tl="n21" linkIndex="10" dir="s" state="o"/>
    <connection from="e_20_21" to="e_21_11" fromLane="2" toLane="2" via=":n21_11_0" tl="n21" linkIndex="11" dir="l" state="o"/>
    <connection from="e_20_30" to="e_30_31" fromLane="1" toLane="1" via=":n30_1_0" dir="l" state="M"/>
    <connection from="e_21_11" to="e_11_12" fromLane="1" toLane="1" via=":n11_3_0" tl="n11" linkIndex="3" dir="r" state="o"/>
    <connection from="e_21_11" to="e_11_01" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="s" state="o"/>
    <connection from="e_21_11" to="e_11_01" fromLane="2" toLane="2" via=":n11_4_1" tl="n11" linkIndex="5" dir="s" state="o"/>
    <connection from="e_21_11" to="e_11_10" fromLane="2" toLane="1" via=":n11_6_0" tl="n11" linkIndex="6" dir="l" state="o"/>
    <connection from="e_21_20" to="e_20_10" fromLane="1" toLane="1" via=":n20_0_0" dir="r" state="s"/>
    <connection from="e_21_20" to="e_20_30" fromLane="2" toLane="1" via=":n20_1_0" dir="l" state="s"/>
    <connection from="e_21_22" to="e_22_32" fromLane="1" toLane="1" via=":n22_7_0" tl="n22" linkIndex="7" dir="r" state="o"/>
    <connection from="e_21_22" to="e_22_23" fromLane="1" toLane="1" via=":n22_8_0" tl="n22" linkIndex="8" dir="s" state="o"/>
    <connection from="e_21_22" to="e_22_23" fromLane="2" toLane="2" via=":n22_8_1" tl="n22" linkIndex="9" dir="s" state="o"/>
    <connection from="e_21_22" to="e_22_12" fromLane="2" toLane="1" via=":n22_10_0" tl="n22" linkIndex="10" dir="l" state="o"/>
    <connection from="e_21_31" to="e_31_30" fromLane="1" toLane="1" via=":n31_4_0" dir="r" state="s"/>
    <connection from="e_21_31" to="e_31_32" fromLane="2" toLane="1" via=":n31_5_0" dir="l" state="s"/>
    <connection from="e_22_12" to="e_12_13" fromLane="1" toLane="1" via=":n12_3_0" dir="r" state="w"/>
    <connection from="e_22_12" to="e_12_02" fromLane="1" toLane="1" via=":n12_4_0" dir="s" state="w"/>
    <connection from="e_22_12" to="e_12_11" fromLane="1" toLane="1" via=":n12_5_0" dir="l" state="w"/>
    <connection from="e_22_21" to="e_21_11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="o"/>
    <connection from="e_22_21" to="e_21_20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="o"/>
    <connection from="e_22_21" to="e_21_20" fromLane="2" toLane="2" via=":n21_1_1" tl="n21" linkIndex="2" dir="s" state="o"/>
    <connection from="e_22_21" to="e_21_31" fromLane="2" toLane="2" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="e_22_23" to="e_23_33" fromLane="1" toLane="1" via=":n23_2_0" dir="r" state="s"/>
    <connection from="e_22_23" to="e_23_13" fromLane="2" toLane="1" via=":n23_3_0" dir="l" state="s"/>
    <connection from="e_22_32" to="e_32_31" fromLane="1" toLane="1" via=":n32_4_0" dir="r" state="s"/>
    <connection from="e_22_32" to="e_32_33" fromLane="1" toLane="1" via=":n32_5_0" dir="l" state="s"/>
    <connection from="e_23_13" to="e_13_03" fromLane="1" toLane="1" via=":n13_0_0" dir="s" state="M"/>
    <connection from="e_23_13" to="e_13_12" fromLane="1" toLane="1" via=":n13_1_0" dir="l" state="s"/>
    <connection from="e_23_22" to="e_22_12" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="o"/>
    <connection from="e_23_22" to="e_22_21" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="s" state="o"/>
    <connection from="e_23_22" to="e_22_21" fromLane="2" toLane="2" via=":n22_1_1" tl="n22" linkIndex="2" dir="s" state="o"/>
    <connection from="e_23_22" to="e_22_32" fromLane="2" toLane="1" via=":n22_3_0" tl="n22" linkIndex="3" dir="l" state="o"/>
    <connection from="e_23_33" to="e_33_32" fromLane="1" toLane="1" via=":n33_1_0" dir="r" state="M"/>
    <connection from="e_30_20" to="e_20_21" fromLane="1" toLane="1" via=":n20_2_0" dir="r" state="s"/>
    <connection from="e_30_20" to="e_20_10" fromLane="1" toLane="1" via=":n20_3_0" dir="s" state="s"/>
    <connection from="e_30_31" to="e_31_32" fromLane="1" toLane="1" via=":n31_2_0" dir="s" state="s"/>
    <connection from="e_30_31" to="e_31_21" fromLane="1" toLane="2" via=":n31_3_0" dir="l" state="s"/>
    <connection from="e_31_21" to="e_21_22" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="e_31_21" to="e_21_11" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="e_31_21" to="e_21_11" fromLane="2" toLane="2" via=":n21_5_1" tl="n21" linkIndex="6" dir="s" state="o"/>
    <connection from="e_31_21" to="e_21_20" fromLane="2" toLane="2" via=":n21_7_0" tl="n21" linkIndex="7" dir="l" state="o"/>
    <connection from="e_31_30" to="e_30_20" fromLane="1" toLane="1" via=":n30_0_0" dir="r" state="M"/>
    <connection from="e_31_32" to="e_32_33" fromLane="1" toLane="1" via=":n32_2_0" dir="s" state="s"/>
    <connection from="e_31_32" to="e_32_22" fromLane="1" toLane="1" via=":n32_3_0" dir="l" state="s"/>
    <connection from="e_32_22" to="e_22_23" fromLane="1" toLane="1" via=":n22_4_0" tl="n22" linkIndex="4" dir="r" state="o"/>
    <connection from="e_32_22" to="e_22_12" fromLane="1" toLane="1" via=":n22_5_0" tl="n22" linkIndex="5" dir="s" state="o"/>
    <connection from="e_32_22" to="e_22_21" fromLane="1" toLane="2" via=":n22_6_0" tl="n22" linkIndex="6" dir="l" state="o"/>
    <connection from="e_32_31" to="e_31_21" fromLane="1" toLane="1" via=":n31_0_0" dir="r" state="s"/>
    <connection from="e_32_31" to="e_31_30" fromLane="1" toLane="1" via=":n31_1_0" dir="s" state="s"/>
    <connection from="e_32_33" to="e_33_23" fromLane="1" toLane="1" via=":n33_0_0" dir="l" state="M"/>
    <connection from="e_33_23" to="e_23_13" fromLane="1" toLane="1" via=":n23_0_0" dir="s" state="s"/>
    <connection from="e_33_23" to="e_23_22" fromLane="1" toLane="2" via=":n23_1_0" dir="l" state="s"/>
    <connection from="e_33_32" to="e_32_22" fromLane="1" toLane="1" via=":n32_0_0" dir="r" state="s"/>
    <connection from="e_33_32" to="e_32_31" fromLane="1" toLane="1" via=":n32_1_0" dir="s" state="s"/>

    <connection from=":n00_0" to="e_00_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n00_1" to="e_00_01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n01_0" to="e_01_00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_1" to="e_01_11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n01_2" to="e_01_02" fromLane="0" toLane="1" via=":n01_6_0" dir="r" state="m"/>
    <connection from=":n01_6" to="e_01_02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n01_3" to="e_01_00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n01_4" to="e_01_11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n01_5" to="e_01_02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_0" to="e_02_01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_1" to="e_02_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n02_2" to="e_02_03" fromLane="0" toLane="1" via=":n02_6_0" dir="r" state="m"/>
    <connection from=":n02_6" to="e_02_03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_3" to="e_02_01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n02_4" to="e_02_12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n02_5" to="e_02_03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03_0" to="e_03_02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n03_1" to="e_03_13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n10_0" to="e_10_00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n10_1" to="e_10_20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n10_2" to="e_10_11" fromLane="0" toLane="1" via=":n10_6_0" dir="r" state="m"/>
    <connection from=":n10_6" to="e_10_11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n10_3" to="e_10_00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_4" to="e_10_20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_5" to="e_10_11" fromLane="0" toLane="1" via=":n10_7_0" dir="l" state="m"/>
    <connection from=":n10_7" to="e_10_11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_0" to="e_11_01" fromLane="0" toLane="1" via=":n11_14_0" dir="r" state="m"/>
    <connection from=":n11_14" to="e_11_01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_1" to="e_11_10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_2" to="e_11_21" fromLane="0" toLane="2" via=":n11_15_0" dir="l" state="m"/>
    <connection from=":n11_15" to="e_11_21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_3" to="e_11_12" fromLane="0" toLane="1" via=":n11_16_0" dir="r" state="m"/>
    <connection from=":n11_16" to="e_11_12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_4" to="e_11_01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_4" to="e_11_01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_6" to="e_11_10" fromLane="0" toLane="1" via=":n11_17_0" dir="l" state="m"/>
    <connection from=":n11_17" to="e_11_10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_7" to="e_11_21" fromLane="0" toLane="1" via=":n11_18_0" dir="r" state="m"/>
    <connection from=":n11_18" to="e_11_21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_8" to="e_11_12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_9" to="e_11_01" fromLane="0" toLane="2" via=":n11_19_0" dir="l" state="m"/>
    <connection from=":n11_19" to="e_11_01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_10" to="e_11_10" fromLane="0" toLane="1" via=":n11_20_0" dir="r" state="m"/>
    <connection from=":n11_20" to="e_11_10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_11" to="e_11_21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_11" to="e_11_21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_13" to="e_11_12" fromLane="0" toLane="1" via=":n11_21_0" dir="l" state="m"/>
    <connection from=":n11_21" to="e_11_12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_0" to="e_12_02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n12_1" to="e_12_11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_2" to="e_12_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_3" to="e_12_13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n12_4" to="e_12_02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_5" to="e_12_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_6" to="e_12_22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n12_7" to="e_12_13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_8" to="e_12_02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_9" to="e_12_11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n12_10" to="e_12_22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_11" to="e_12_13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n13_0" to="e_13_03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_1" to="e_13_12" fromLane="0" toLane="1" via=":n13_6_0" dir="l" state="m"/>
    <connection from=":n13_6" to="e_13_12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_2" to="e_13_23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n13_3" to="e_13_03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n13_4" to="e_13_12" fromLane="0" toLane="1" via=":n13_7_0" dir="r" state="m"/>
    <connection from=":n13_7" to="e_13_12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_5" to="e_13_23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_0" to="e_20_10" fromLane="0" toLane="1" via=":n20_6_0" dir="r" state="m"/>
    <connection from=":n20_6" to="e_20_10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n20_1" to="e_20_30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n20_2" to="e_20_21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n20_3" to="e_20_10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_4" to="e_20_30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_5" to="e_20_21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n21_0" to="e_21_11" fromLane="0" toLane="1" via=":n21_16_0" dir="r" state="m"/>
    <connection from=":n21_16" to="e_21_11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_1" to="e_21_20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_1" to="e_21_20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_3" to="e_21_31" fromLane="0" toLane="2" via=":n21_17_0" dir="l" state="m"/>
    <connection from=":n21_17" to="e_21_31" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_4" to="e_21_22" fromLane="0" toLane="1" via=":n21_18_0" dir="r" state="m"/>
    <connection from=":n21_18" to="e_21_22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_5" to="e_21_11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_5" to="e_21_11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_7" to="e_21_20" fromLane="0" toLane="2" via=":n21_19_0" dir="l" state="m"/>
    <connection from=":n21_19" to="e_21_20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_8" to="e_21_31" fromLane="0" toLane="1" via=":n21_20_0" dir="r" state="m"/>
    <connection from=":n21_20" to="e_21_31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_9" to="e_21_22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_9" to="e_21_22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_11" to="e_21_11" fromLane="0" toLane="2" via=":n21_21_0" dir="l" state="m"/>
    <connection from=":n21_21" to="e_21_11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_12" to="e_21_20" fromLane="0" toLane="1" via=":n21_22_0" dir="r" state="m"/>
    <connection from=":n21_22" to="e_21_20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_13" to="e_21_31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_13" to="e_21_31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_15" to="e_21_22" fromLane="0" toLane="2" via=":n21_23_0" dir="l" state="m"/>
    <connection from=":n21_23" to="e_21_22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_0" to="e_22_12" fromLane="0" toLane="1" via=":n22_14_0" dir="r" state="m"/>
    <connection from=":n22_14" to="e_22_12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_1" to="e_22_21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_1" to="e_22_21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_3" to="e_22_32" fromLane="0" toLane="1" via=":n22_15_0" dir="l" state="m"/>
    <connection from=":n22_15" to="e_22_32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_4" to="e_22_23" fromLane="0" toLane="1" via=":n22_16_0" dir="r" state="m"/>
    <connection from=":n22_16" to="e_22_23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_5" to="e_22_12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_6" to="e_22_21" fromLane="0" toLane="2" via=":n22_17_0" dir="l" state="m"/>
    <connection from=":n22_17" to="e_22_21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_7" to="e_22_32" fromLane="0" toLane="1" via=":n22_18_0" dir="r" state="m"/>
    <connection from=":n22_18" to="e_22_32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_8" to="e_22_23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_8" to="e_22_23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_10" to="e_22_12" fromLane="0" toLane="1" via=":n22_19_0" dir="l" state="m"/>
    <connection from=":n22_19" to="e_22_12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_11" to="e_22_21" fromLane="0" toLane="1" via=":n22_20_0" dir="r" state="m"/>
    <connection from=":n22_20" to="e_22_21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_12" to="e_22_32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_13" to="e_22_23" fromLane="0" toLane="2" via=":n22_21_0" dir="l" state="m"/>
    <connection from=":n22_21" to="e_22_23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n23_0" to="e_23_13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_1" to="e_23_22" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n23_2" to="e_23_33" fromLane="0" toLane="1" via=":n23_6_0" dir="r" state="m"/>
    <connection from=":n23_6" to="e_23_33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_3" to="e_23_13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n23_4" to="e_23_22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n23_5" to="e_23_33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_0" to="e_30_20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n30_1" to="e_30_31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n31_0" to="e_31_21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n31_1" to="e_31_30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_2" to="e_31_32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_3" to="e_31_21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n31_4" to="e_31_30" fromLane="0" toLane="1" via=":n31_6_0" dir="r" state="m"/>
    <connection from=":n31_6" to="e_31_30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_5" to="e_31_32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n32_0" to="e_32_22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n32_1" to="e_32_31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_2" to="e_32_33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_3" to="e_32_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n32_4" to="e_32_31" fromLane="0" toLane="1" via=":n32_6_0" dir="r" state="m"/>
    <connection from=":n32_6" to="e_32_31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_5" to="e_32_33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n33_0" to="e_33_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n33_1" to="e_33_32" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":n00_w0" to="e_00_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_01_00" to=":n00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_w1" to="e_00_01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_10_00" to=":n00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c0" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c1" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c2" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w0" to=":n01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w0" to="e_01_00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_02_01" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w1" to=":n01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w1" to="e_01_02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_11_01" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w2" to=":n01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w2" to="e_01_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_00_01" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c0" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c1" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c2" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w0" to=":n02_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w0" to="e_02_01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_03_02" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w1" to=":n02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w1" to="e_02_03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_12_02" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w2" to=":n02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w2" to="e_02_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_01_02" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w0" to="e_03_02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_13_03" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w1" to="e_03_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_02_03" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c0" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c1" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c2" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w0" to=":n10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w0" to="e_10_00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_11_10" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w1" to=":n10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w1" to="e_10_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_20_10" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w2" to=":n10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w2" to="e_10_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_00_10" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c0" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c1" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c2" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c3" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w0" to=":n11_c3" fromLane="0" toLane="0" tl="n11" linkIndex="17" dir="s" state="M"/>
    <connection from=":n11_w0" to="e_11_01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_12_11" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w1" to=":n11_c0" fromLane="0" toLane="0" tl="n11" linkIndex="14" dir="s" state="M"/>
    <connection from=":n11_w1" to="e_11_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_21_11" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w2" to=":n11_c1" fromLane="0" toLane="0" tl="n11" linkIndex="15" dir="s" state="M"/>
    <connection from=":n11_w2" to="e_11_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_10_11" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w3" to=":n11_c2" fromLane="0" toLane="0" tl="n11" linkIndex="16" dir="s" state="M"/>
    <connection from=":n11_w3" to="e_11_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_01_11" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w0" to="e_12_02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_13_12" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w1" to="e_12_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_22_12" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w2" to="e_12_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_11_12" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w3" to="e_12_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_02_12" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c0" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c1" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c2" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w0" to=":n13_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w0" to="e_13_03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_23_13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w1" to="e_13_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_12_13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w2" to="e_13_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_03_13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c0" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c1" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c2" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w0" to=":n20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w0" to="e_20_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_21_20" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w1" to=":n20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w1" to="e_20_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_30_20" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w2" to=":n20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w2" to="e_20_30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_10_20" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c0" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c1" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c2" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c3" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w0" to=":n21_c3" fromLane="0" toLane="0" tl="n21" linkIndex="19" dir="s" state="M"/>
    <connection from=":n21_w0" to="e_21_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_22_21" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w1" to=":n21_c0" fromLane="0" toLane="0" tl="n21" linkIndex="16" dir="s" state="M"/>
    <connection from=":n21_w1" to="e_21_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_31_21" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w2" to=":n21_c1" fromLane="0" toLane="0" tl="n21" linkIndex="17" dir="s" state="M"/>
    <connection from=":n21_w2" to="e_21_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_20_21" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w3" to=":n21_c2" fromLane="0" toLane="0" tl="n21" linkIndex="18" dir="s" state="M"/>
    <connection from=":n21_w3" to="e_21_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_11_21" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c0" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c1" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c2" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c3" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to=":n22_c3" fromLane="0" toLane="0" tl="n22" linkIndex="17" dir="s" state="M"/>
    <connection from=":n22_w0" to="e_22_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_23_22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="14" dir="s" state="M"/>
    <connection from=":n22_w1" to="e_22_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_32_22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w2" to=":n22_c1" fromLane="0" toLane="0" tl="n22" linkIndex="15" dir="s" state="M"/>
    <connection from=":n22_w2" to="e_22_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_21_22" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w3" to=":n22_c2" fromLane="0" toLane="0" tl="n22" linkIndex="16" dir="s" state="M"/>
    <connection from=":n22_w3" to="e_22_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_12_22" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w0" to="e_23_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_33_23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w1" to="e_23_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_22_23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w2" to="e_23_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_13_23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to="e_30_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_31_30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to="e_30_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_20_30" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c0" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c1" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c2" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w0" to=":n31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w0" to="e_31_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_32_31" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w1" to=":n31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w1" to="e_31_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_30_31" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w2" to=":n31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w2" to="e_31_30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_21_31" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c0" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c1" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c2" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w0" to=":n32_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w0" to="e_32_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_33_32" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w1" to=":n32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w1" to="e_32_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_31_32" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w2" to=":n32_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w2" to="e_32_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_22_32" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w0" to="e_33_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_32_33" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w1" to="e_33_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_23_33" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
