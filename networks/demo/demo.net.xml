<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 02:35:06 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="demo.nod.xml"/>
        <edge-files value="demo.edg.xml"/>
        <connection-files value="demo.con.xml"/>
    </input>

    <output>
        <output-file value="demo.net.xml"/>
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
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

    <random_number>
        <seed value="1"/>
    </random_number>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-250.00,-200.00,500.00,200.00" origBoundary="-250.00,-200.00,500.00,200.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="-1.60,10.40 -1.95,7.95 -3.00,6.20 -3.20,6.08"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="-1.60,10.40 -1.05,5.15 -0.94,4.89"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="-3.20,6.08 -4.75,5.15 -7.20,4.80"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="-0.94,4.89 0.60,1.40 3.35,-0.85 7.20,-1.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="7.20,4.80 4.75,5.15 3.00,6.20 2.88,6.40"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="7.20,4.80 -7.20,4.80"/>
        <lane id=":C_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="7.20,1.60 3.56,0.89"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="2.88,6.40 1.95,7.95 1.60,10.40"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="3.56,0.89 3.35,0.85 0.60,-1.40 -1.05,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1.60,-10.40 1.95,-7.95 3.00,-6.20 3.20,-6.08"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" shape="1.60,-10.40 1.05,-5.15 0.94,-4.89"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="3.20,-6.08 4.75,-5.15 7.20,-4.80"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" shape="0.94,-4.89 -0.60,-1.40 -3.35,0.85 -7.20,1.60"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="-7.20,-4.80 -4.75,-5.15 -3.00,-6.20 -2.88,-6.40"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="-7.20,-4.80 7.20,-4.80"/>
        <lane id=":C_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" shape="-7.20,-1.60 -3.56,-0.89"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="-2.88,-6.40 -1.95,-7.95 -1.60,-10.40"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" shape="-3.56,-0.89 -3.35,-0.85 -0.60,1.40 1.05,5.15 1.60,10.40"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="C_N N_C">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,8.40 -3.20,8.40"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="C_E E_C">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="5.20,-6.40 5.20,6.40"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="C_S S_C">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="-3.20,-8.40 3.20,-8.40"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="C_W W_C">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="-5.20,6.40 -5.20,-6.40"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="-7.20,6.40 -7.20,8.40 -5.20,10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.98,6.51"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.20,10.40 5.20,10.40 7.20,8.40 7.20,6.40 5.98,6.51 4.98,6.84 4.20,7.40 3.64,8.18 3.31,9.18"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.20,-6.40 7.20,-8.40 5.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="-3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -5.98,-6.51 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="257.20,4.80 242.80,4.80"/>
        <lane id=":E_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="257.20,1.60 242.80,1.60"/>
    </edge>
    <edge id=":E_2" function="internal">
        <lane id=":E_2_0" index="0" speed="9.08" length="3.26" shape="257.20,1.60 254.02,0.88"/>
    </edge>
    <edge id=":E_8" function="internal">
        <lane id=":E_8_0" index="0" speed="9.08" length="15.32" shape="254.02,0.88 253.35,0.73 250.60,-1.90 248.95,-6.27 248.40,-12.40"/>
    </edge>
    <edge id=":E_3" function="internal">
        <lane id=":E_3_0" index="0" speed="7.02" length="10.69" shape="251.60,-12.40 251.95,-9.07 253.00,-6.70 254.75,-5.27 257.20,-4.80"/>
    </edge>
    <edge id=":E_4" function="internal">
        <lane id=":E_4_0" index="0" disallow="pedestrian" speed="9.08" length="18.58" shape="251.60,-12.40 251.05,-6.27 249.40,-1.90 246.65,0.72 242.80,1.60"/>
    </edge>
    <edge id=":E_5" function="internal">
        <lane id=":E_5_0" index="0" disallow="pedestrian" speed="7.02" length="10.69" shape="242.80,-4.80 245.25,-5.27 247.00,-6.70 248.05,-9.07 248.40,-12.40"/>
    </edge>
    <edge id=":E_6" function="internal">
        <lane id=":E_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="242.80,-4.80 257.20,-4.80"/>
        <lane id=":E_6_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" shape="242.80,-1.60 257.20,-1.60"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.20" width="3.20" shape="242.80,6.40 242.80,8.40 257.20,6.40 257.20,3.20 257.20,0.00 257.20,-3.20 257.20,-6.40 253.20,-12.40 250.00,-12.40 246.80,-12.40 242.80,-8.40 242.80,-6.40"/>
    </edge>
    <edge id=":ES_w0" function="walkingarea">
        <lane id=":ES_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="250.00,-150.00 253.20,-150.00 246.80,-150.00 250.00,-150.00"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="-3.20,200.00 -5.20,200.00 5.20,200.00 3.20,200.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="3.20,-200.00 5.20,-200.00 -5.20,-200.00 -3.20,-200.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.80" width="2.00" shape="-250.00,-6.40 -250.00,-8.40 -250.00,8.40 -250.00,6.40"/>
    </edge>
    <edge id=":X_w0" function="walkingarea">
        <lane id=":X_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.60" width="3.20" shape="500.00,0.00 500.00,3.20 500.00,6.40 500.00,-6.40 500.00,-3.20 500.00,0.00"/>
    </edge>

    <edge id="C_E" from="C" to="E" priority="3">
        <lane id="C_E_0" index="0" allow="pedestrian" speed="13.89" length="235.60" width="2.00" shape="7.20,-7.40 242.80,-7.40"/>
        <lane id="C_E_1" index="1" disallow="pedestrian" speed="13.89" length="235.60" shape="7.20,-4.80 242.80,-4.80"/>
        <lane id="C_E_2" index="2" disallow="pedestrian" speed="13.89" length="235.60" shape="7.20,-1.60 242.80,-1.60"/>
    </edge>
    <edge id="C_N" from="C" to="N" priority="2">
        <lane id="C_N_0" index="0" allow="pedestrian" speed="11.11" length="189.60" width="2.00" shape="4.20,10.40 4.20,200.00"/>
        <lane id="C_N_1" index="1" disallow="pedestrian" speed="11.11" length="189.60" shape="1.60,10.40 1.60,200.00"/>
    </edge>
    <edge id="C_S" from="C" to="S" priority="2">
        <lane id="C_S_0" index="0" allow="pedestrian" speed="11.11" length="189.60" width="2.00" shape="-4.20,-10.40 -4.20,-200.00"/>
        <lane id="C_S_1" index="1" disallow="pedestrian" speed="11.11" length="189.60" shape="-1.60,-10.40 -1.60,-200.00"/>
    </edge>
    <edge id="C_W" from="C" to="W" priority="3">
        <lane id="C_W_0" index="0" allow="pedestrian" speed="13.89" length="242.80" width="2.00" shape="-7.20,7.40 -250.00,7.40"/>
        <lane id="C_W_1" index="1" disallow="pedestrian" speed="13.89" length="242.80" shape="-7.20,4.80 -250.00,4.80"/>
        <lane id="C_W_2" index="2" disallow="pedestrian" speed="13.89" length="242.80" shape="-7.20,1.60 -250.00,1.60"/>
    </edge>
    <edge id="ES_E" from="ES" to="E" priority="1">
        <lane id="ES_E_0" index="0" speed="11.11" length="137.60" shape="251.60,-150.00 251.60,-12.40"/>
    </edge>
    <edge id="E_C" from="E" to="C" priority="3">
        <lane id="E_C_0" index="0" allow="pedestrian" speed="13.89" length="235.60" width="2.00" shape="242.80,7.40 7.20,7.40"/>
        <lane id="E_C_1" index="1" disallow="pedestrian" speed="13.89" length="235.60" shape="242.80,4.80 7.20,4.80"/>
        <lane id="E_C_2" index="2" disallow="pedestrian" speed="13.89" length="235.60" shape="242.80,1.60 7.20,1.60"/>
    </edge>
    <edge id="E_ES" from="E" to="ES" priority="1">
        <lane id="E_ES_0" index="0" speed="11.11" length="137.60" shape="248.40,-12.40 248.40,-150.00"/>
    </edge>
    <edge id="E_X" from="E" to="X" priority="3">
        <lane id="E_X_0" index="0" speed="13.89" length="242.80" shape="257.20,-4.80 500.00,-4.80"/>
        <lane id="E_X_1" index="1" speed="13.89" length="242.80" shape="257.20,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="N_C" from="N" to="C" priority="2">
        <lane id="N_C_0" index="0" allow="pedestrian" speed="11.11" length="189.60" width="2.00" shape="-4.20,200.00 -4.20,10.40"/>
        <lane id="N_C_1" index="1" disallow="pedestrian" speed="11.11" length="189.60" shape="-1.60,200.00 -1.60,10.40"/>
    </edge>
    <edge id="S_C" from="S" to="C" priority="2">
        <lane id="S_C_0" index="0" allow="pedestrian" speed="11.11" length="189.60" width="2.00" shape="4.20,-200.00 4.20,-10.40"/>
        <lane id="S_C_1" index="1" disallow="pedestrian" speed="11.11" length="189.60" shape="1.60,-200.00 1.60,-10.40"/>
    </edge>
    <edge id="W_C" from="W" to="C" priority="3">
        <lane id="W_C_0" index="0" allow="pedestrian" speed="13.89" length="242.80" width="2.00" shape="-250.00,-7.40 -7.20,-7.40"/>
        <lane id="W_C_1" index="1" disallow="pedestrian" speed="13.89" length="242.80" shape="-250.00,-4.80 -7.20,-4.80"/>
        <lane id="W_C_2" index="2" disallow="pedestrian" speed="13.89" length="242.80" shape="-250.00,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="X_E" from="X" to="E" priority="3">
        <lane id="X_E_0" index="0" speed="13.89" length="242.80" shape="500.00,4.80 257.20,4.80"/>
        <lane id="X_E_1" index="1" speed="13.89" length="242.80" shape="500.00,1.60 257.20,1.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="N_C_0 N_C_1 E_C_0 E_C_1 E_C_2 S_C_0 S_C_1 W_C_0 W_C_1 W_C_2 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_14_0 :C_1_0 :C_15_0 :C_16_0 :C_4_0 :C_4_1 :C_17_0 :C_18_0 :C_8_0 :C_19_0 :C_20_0 :C_11_0 :C_11_1 :C_21_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="-5.20,10.40 5.20,10.40 5.42,9.29 5.70,8.90 6.09,8.62 6.59,8.46 7.20,8.40 7.20,-8.40 6.09,-8.62 5.70,-8.90 5.42,-9.29 5.26,-9.79 5.20,-10.40 -5.20,-10.40 -5.42,-9.29 -5.70,-8.90 -6.09,-8.62 -6.59,-8.46 -7.20,-8.40 -7.20,8.40 -6.09,8.62 -5.70,8.90 -5.42,9.29 -5.26,9.79">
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
    <junction id="E" type="priority_stop" x="250.00" y="0.00" incLanes="X_E_0 X_E_1 ES_E_0 C_E_0 C_E_1 C_E_2" intLanes=":E_0_0 :E_0_1 :E_8_0 :E_3_0 :E_4_0 :E_5_0 :E_6_0 :E_6_1" shape="257.20,6.40 257.20,-6.40 254.98,-7.07 254.20,-7.90 253.64,-9.07 253.31,-10.57 253.20,-12.40 246.80,-12.40 246.36,-10.18 245.80,-9.40 245.02,-8.84 244.02,-8.51 242.80,-8.40 242.80,8.40 245.89,8.25 248.15,7.88 251.85,6.92 254.11,6.55">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="ES" type="dead_end" x="250.00" y="-150.00" incLanes="E_ES_0" intLanes="" shape="250.00,-150.00 246.80,-150.00 250.00,-150.00"/>
    <junction id="N" type="dead_end" x="0.00" y="200.00" incLanes="C_N_0 C_N_1" intLanes="" shape="0.00,200.00 5.20,200.00 0.00,200.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-200.00" incLanes="C_S_0 C_S_1" intLanes="" shape="0.00,-200.00 -5.20,-200.00 0.00,-200.00"/>
    <junction id="W" type="dead_end" x="-250.00" y="0.00" incLanes="C_W_0 C_W_1 C_W_2" intLanes="" shape="-250.00,0.00 -250.00,8.40 -250.00,0.00"/>
    <junction id="X" type="dead_end" x="500.00" y="0.00" incLanes="E_X_0 E_X_1" intLanes="" shape="500.00,0.00 500.00,-6.40 500.00,0.00"/>

    <junction id=":C_14_0" type="internal" x="-3.20" y="6.08" incLanes=":C_0_0" intLanes=":C_4_0 :C_4_1 :C_9_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_15_0" type="internal" x="-0.94" y="4.89" incLanes=":C_2_0 S_C_1" intLanes=":C_4_0 :C_4_1 :C_6_0 :C_7_0 :C_8_0 :C_11_0 :C_11_1 :C_13_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_16_0" type="internal" x="2.88" y="6.40" incLanes=":C_3_0" intLanes=":C_8_0 :C_13_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_17_0" type="internal" x="3.56" y="0.89" incLanes=":C_6_0 W_C_1 W_C_2" intLanes=":C_1_0 :C_2_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_11_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_18_0" type="internal" x="3.20" y="-6.08" incLanes=":C_7_0" intLanes=":C_2_0 :C_11_0 :C_11_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_19_0" type="internal" x="0.94" y="-4.89" incLanes=":C_9_0 N_C_1" intLanes=":C_0_0 :C_1_0 :C_4_0 :C_4_1 :C_6_0 :C_11_0 :C_11_1 :C_13_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_20_0" type="internal" x="-2.88" y="-6.40" incLanes=":C_10_0" intLanes=":C_1_0 :C_6_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_21_0" type="internal" x="-3.56" y="-0.89" incLanes=":C_13_0 E_C_1 E_C_2" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_4_1 :C_8_0 :C_9_0 :C_c0_0 :C_c3_0"/>
    <junction id=":E_8_0" type="internal" x="254.02" y="0.88" incLanes=":E_2_0 C_E_1 C_E_2" intLanes=":E_4_0 :E_5_0 :E_6_0 :E_6_1"/>

    <connection from="C_E" to="E_ES" fromLane="1" toLane="0" via=":E_5_0" dir="r" state="M"/>
    <connection from="C_E" to="E_X" fromLane="1" toLane="0" via=":E_6_0" dir="s" state="M"/>
    <connection from="C_E" to="E_X" fromLane="2" toLane="1" via=":E_6_1" dir="s" state="M"/>
    <connection from="ES_E" to="E_X" fromLane="0" toLane="0" via=":E_3_0" dir="r" state="s"/>
    <connection from="ES_E" to="E_C" fromLane="0" toLane="2" via=":E_4_0" dir="l" state="s"/>
    <connection from="E_C" to="C_N" fromLane="1" toLane="1" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="E_C" to="C_W" fromLane="1" toLane="1" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="E_C" to="C_W" fromLane="2" toLane="2" via=":C_4_1" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="E_C" to="C_S" fromLane="2" toLane="1" via=":C_6_0" tl="C" linkIndex="6" dir="l" state="o"/>
    <connection from="N_C" to="C_W" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="N_C" to="C_S" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="N_C" to="C_E" fromLane="1" toLane="2" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="S_C" to="C_E" fromLane="1" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="r" state="o"/>
    <connection from="S_C" to="C_N" fromLane="1" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="s" state="o"/>
    <connection from="S_C" to="C_W" fromLane="1" toLane="2" via=":C_9_0" tl="C" linkIndex="9" dir="l" state="o"/>
    <connection from="W_C" to="C_S" fromLane="1" toLane="1" via=":C_10_0" tl="C" linkIndex="10" dir="r" state="o"/>
    <connection from="W_C" to="C_E" fromLane="1" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="s" state="o"/>
    <connection from="W_C" to="C_E" fromLane="2" toLane="2" via=":C_11_1" tl="C" linkIndex="12" dir="s" state="o"/>
    <connection from="W_C" to="C_N" fromLane="2" toLane="1" via=":C_13_0" tl="C" linkIndex="13" dir="l" state="o"/>
    <connection from="X_E" to="E_C" fromLane="0" toLane="1" via=":E_0_0" dir="s" state="M"/>
    <connection from="X_E" to="E_C" fromLane="1" toLane="2" via=":E_0_1" dir="s" state="M"/>
    <connection from="X_E" to="E_ES" fromLane="1" toLane="0" via=":E_2_0" dir="l" state="s"/>

    <connection from=":C_0" to="C_W" fromLane="0" toLane="1" via=":C_14_0" dir="r" state="m"/>
    <connection from=":C_14" to="C_W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="C_S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="C_E" fromLane="0" toLane="2" via=":C_15_0" dir="l" state="m"/>
    <connection from=":C_15" to="C_E" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_3" to="C_N" fromLane="0" toLane="1" via=":C_16_0" dir="r" state="m"/>
    <connection from=":C_16" to="C_N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_4" to="C_W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_4" to="C_W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_6" to="C_S" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="C_S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_7" to="C_E" fromLane="0" toLane="1" via=":C_18_0" dir="r" state="m"/>
    <connection from=":C_18" to="C_E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_8" to="C_N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="C_W" fromLane="0" toLane="2" via=":C_19_0" dir="l" state="m"/>
    <connection from=":C_19" to="C_W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_10" to="C_S" fromLane="0" toLane="1" via=":C_20_0" dir="r" state="m"/>
    <connection from=":C_20" to="C_S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_11" to="C_E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="C_E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_13" to="C_N" fromLane="0" toLane="1" via=":C_21_0" dir="l" state="m"/>
    <connection from=":C_21" to="C_N" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E_0" to="E_C" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E_0" to="E_C" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E_2" to="E_ES" fromLane="0" toLane="0" via=":E_8_0" dir="l" state="m"/>
    <connection from=":E_8" to="E_ES" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_3" to="E_X" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_4" to="E_C" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E_5" to="E_ES" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_6" to="E_X" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_6" to="E_X" fromLane="1" toLane="1" dir="s" state="M"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="17" dir="s" state="M"/>
    <connection from=":C_w0" to="C_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N_C" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="14" dir="s" state="M"/>
    <connection from=":C_w1" to="C_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E_C" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="15" dir="s" state="M"/>
    <connection from=":C_w2" to="C_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S_C" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="16" dir="s" state="M"/>
    <connection from=":C_w3" to="C_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W_C" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E_X" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E_ES" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="X_E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ES_E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ES_w0" to="ES_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E_ES" to=":ES_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_w0" to="X_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E_X" to=":X_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
