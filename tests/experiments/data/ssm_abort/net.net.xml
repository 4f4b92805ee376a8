<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,330.00,260.00" origBoundary="0.00,0.00,330.00,260.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="11.12" length="28.38" shape="-8.00,9.60 -6.90,1.90 -3.60,-3.60 1.90,-6.90 9.60,-8.00"/>
        <lane id=":A0_0_1" index="1" speed="10.10" length="23.22" shape="-4.80,9.60 -3.90,3.30 -1.20,-1.20 3.30,-3.90 9.60,-4.80"/>
        <lane id=":A0_0_2" index="2" speed="8.96" length="18.06" shape="-1.60,9.60 -0.90,4.70 1.20,1.20 4.70,-0.90 9.60,-1.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="3.90" length="2.58" shape="9.60,8.00 8.90,8.10 8.40,8.40 8.10,8.90 8.00,9.60"/>
        <lane id=":A0_3_1" index="1" speed="6.08" length="7.74" shape="9.60,4.80 7.50,5.10 6.00,6.00 5.10,7.50 4.80,9.60"/>
        <lane id=":A0_3_2" index="2" speed="7.66" length="12.90" shape="9.60,1.60 6.10,2.10 3.60,3.60 2.10,6.10 1.60,9.60"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.75" width="3.20" shape="-9.60,9.60 -6.40,9.60 -3.20,9.60 0.00,9.60 3.20,9.60 6.40,9.60 9.60,9.60 9.60,6.40 9.60,3.20 9.60,-0.00 9.60,-3.20 9.60,-6.40 9.60,-9.60"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="25.00" length="27.20" shape="-8.00,143.60 -8.00,116.40"/>
        <lane id=":A1_0_1" index="1" speed="25.00" length="27.20" shape="-4.80,143.60 -4.80,116.40"/>
        <lane id=":A1_0_2" index="2" speed="25.00" length="27.20" shape="-1.60,143.60 -1.60,116.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="10.88" length="6.03" shape="-1.60,143.60 -0.89,137.62"/>
        <lane id=":A1_3_1" index="1" speed="10.36" length="5.01" shape="-1.60,143.60 -0.89,138.64"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="3.65" length="1.44" shape="-1.60,143.60 -0.80,142.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="10.88" length="21.12" shape="-0.89,137.62 -0.65,135.55 2.20,129.80 6.95,126.35 13.60,125.20"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="10.36" length="19.50" shape="-0.89,138.64 -0.65,136.95 2.20,132.20 6.95,129.35 13.60,128.40"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="3.65" length="3.23" shape="-0.80,142.40 0.00,142.00 0.80,142.40 1.60,143.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="13.60,138.00 11.15,138.35 9.40,139.40 8.35,141.15 8.00,143.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="11.36" length="29.67" shape="13.60,134.80 5.55,133.65 -0.20,130.20 -3.65,124.45 -4.80,116.40"/>
        <lane id=":A1_7_1" index="1" speed="10.36" length="24.51" shape="13.60,131.60 6.95,130.65 2.20,127.80 -0.65,123.05 -1.60,116.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="3.65" length="4.67" shape="13.60,131.60 12.40,130.80 12.00,130.00 12.40,129.20 13.60,128.40"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="6.51" length="9.03" shape="8.00,116.40 8.35,118.85 9.40,120.60 11.15,121.65 13.60,122.00"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="25.00" length="27.20" shape="8.00,116.40 8.00,143.60"/>
        <lane id=":A1_11_1" index="1" speed="25.00" length="27.20" shape="4.80,116.40 4.80,143.60"/>
        <lane id=":A1_11_2" index="2" speed="25.00" length="27.20" shape="1.60,116.40 1.60,143.60"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="3.65" length="1.44" shape="1.60,116.40 0.80,117.60"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="3.65" length="3.23" shape="0.80,117.60 0.00,118.00 -0.80,117.60 -1.60,116.40"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="-9.60,143.60 -6.40,143.60 -3.20,143.60 0.00,143.60 3.20,143.60 6.40,143.60 9.60,143.60 13.60,139.60 13.60,136.40 13.60,133.20 13.60,130.00 13.60,126.80 13.60,123.60 13.60,120.40 9.60,116.40 6.40,116.40 3.20,116.40 0.00,116.40 -3.20,116.40 -6.40,116.40 -9.60,116.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="11.12" length="28.38" shape="9.60,268.00 1.90,266.90 -3.60,263.60 -6.90,258.10 -8.00,250.40"/>
        <lane id=":A2_0_1" index="1" speed="10.10" length="23.22" shape="9.60,264.80 3.30,263.90 -1.20,261.20 -3.90,256.70 -4.80,250.40"/>
        <lane id=":A2_0_2" index="2" speed="8.96" length="18.06" shape="9.60,261.60 4.70,260.90 1.20,258.80 -0.90,255.30 -1.60,250.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.90" length="2.58" shape="8.00,250.40 8.10,251.10 8.40,251.60 8.90,251.90 9.60,252.00"/>
        <lane id=":A2_3_1" index="1" speed="6.08" length="7.74" shape="4.80,250.40 5.10,252.50 6.00,254.00 7.50,254.90 9.60,255.20"/>
        <lane id=":A2_3_2" index="2" speed="7.66" length="12.90" shape="1.60,250.40 2.10,253.90 3.60,256.40 6.10,257.90 9.60,258.40"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.75" width="3.20" shape="9.60,269.60 9.60,266.40 9.60,263.20 9.60,260.00 9.60,256.80 9.60,253.60 9.60,250.40 6.40,250.40 3.20,250.40 0.00,250.40 -3.20,250.40 -6.40,250.40 -9.60,250.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="102.00,13.60 101.65,11.15 100.60,9.40 98.85,8.35 96.40,8.00"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="11.36" length="29.67" shape="105.20,13.60 106.35,5.55 109.80,-0.20 115.55,-3.65 123.60,-4.80"/>
        <lane id=":B0_1_1" index="1" speed="10.36" length="24.51" shape="108.40,13.60 109.35,6.95 112.20,2.20 116.95,-0.65 123.60,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="3.65" length="4.67" shape="108.40,13.60 109.20,12.40 110.00,12.00 110.80,12.40 111.60,13.60"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" shape="123.60,8.00 121.15,8.35 119.40,9.40 118.35,11.15 118.00,13.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="25.00" length="27.20" shape="123.60,8.00 96.40,8.00"/>
        <lane id=":B0_5_1" index="1" speed="25.00" length="27.20" shape="123.60,4.80 96.40,4.80"/>
        <lane id=":B0_5_2" index="2" speed="25.00" length="27.20" shape="123.60,1.60 96.40,1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="3.65" length="1.44" shape="123.60,1.60 122.40,0.80"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="3.65" length="3.23" shape="122.40,0.80 122.00,0.00 122.40,-0.80 123.60,-1.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="25.00" length="27.20" shape="96.40,-8.00 123.60,-8.00"/>
        <lane id=":B0_9_1" index="1" speed="25.00" length="27.20" shape="96.40,-4.80 123.60,-4.80"/>
        <lane id=":B0_9_2" index="2" speed="25.00" length="27.20" shape="96.40,-1.60 123.60,-1.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="10.88" length="6.03" shape="96.40,-1.60 102.38,-0.89"/>
        <lane id=":B0_12_1" index="1" speed="10.36" length="5.01" shape="96.40,-1.60 101.36,-0.89"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="3.65" length="1.44" shape="96.40,-1.60 97.60,-0.80"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="10.88" length="21.12" shape="102.38,-0.89 104.45,-0.65 110.20,2.20 113.65,6.95 114.80,13.60"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="10.36" length="19.50" shape="101.36,-0.89 103.05,-0.65 107.80,2.20 110.65,6.95 111.60,13.60"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="3.65" length="3.23" shape="97.60,-0.80 98.00,0.00 97.60,0.80 96.40,1.60"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="100.40,13.60 103.60,13.60 106.80,13.60 110.00,13.60 113.20,13.60 116.40,13.60 119.60,13.60 123.60,9.60 123.60,6.40 123.60,3.20 123.60,0.00 123.60,-3.20 123.60,-6.40 123.60,-9.60 96.40,-9.60 96.40,-6.40 96.40,-3.20 96.40,0.00 96.40,3.20 96.40,6.40 96.40,9.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="102.00,143.60 101.65,141.15 100.60,139.40 98.85,138.35 96.40,138.00"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="25.00" length="27.20" shape="102.00,143.60 102.00,116.40"/>
        <lane id=":B1_1_1" index="1" speed="25.00" length="27.20" shape="105.20,143.60 105.20,116.40"/>
        <lane id=":B1_1_2" index="2" speed="25.00" length="27.20" shape="108.40,143.60 108.40,116.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.36" length="5.01" shape="108.40,143.60 109.11,138.64"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="3.65" length="1.44" shape="108.40,143.60 109.20,142.40"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="10.36" length="19.50" shape="109.11,138.64 109.35,136.95 112.20,132.20 116.95,129.35 123.60,128.40"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="3.65" length="3.23" shape="109.20,142.40 110.00,142.00 110.80,142.40 111.60,143.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="123.60,138.00 121.15,138.35 119.40,139.40 118.35,141.15 118.00,143.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="25.00" length="27.20" shape="123.60,138.00 96.40,138.00"/>
        <lane id=":B1_7_1" index="1" speed="25.00" length="27.20" shape="123.60,134.80 96.40,134.80"/>
        <lane id=":B1_7_2" index="2" speed="25.00" length="27.20" shape="123.60,131.60 96.40,131.60"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="10.36" length="24.51" shape="123.60,131.60 116.95,130.65 112.20,127.80 109.35,123.05 108.40,116.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="4.67" shape="123.60,131.60 122.40,130.80 122.00,130.00 122.40,129.20 123.60,128.40"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="118.00,116.40 118.35,118.85 119.40,120.60 121.15,121.65 123.60,122.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="25.00" length="27.20" shape="118.00,116.40 118.00,143.60"/>
        <lane id=":B1_13_1" index="1" speed="25.00" length="27.20" shape="114.80,116.40 114.80,143.60"/>
        <lane id=":B1_13_2" index="2" speed="25.00" length="27.20" shape="111.60,116.40 111.60,143.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="10.36" length="5.01" shape="111.60,116.40 110.89,121.36"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="3.65" length="1.44" shape="111.60,116.40 110.80,117.60"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="10.36" length="19.50" shape="110.89,121.36 110.65,123.05 107.80,127.80 103.05,130.65 96.40,131.60"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="3.65" length="3.23" shape="110.80,117.60 110.00,118.00 109.20,117.60 108.40,116.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="6.51" length="9.03" shape="96.40,122.00 98.85,121.65 100.60,120.60 101.65,118.85 102.00,116.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="25.00" length="27.20" shape="96.40,122.00 123.60,122.00"/>
        <lane id=":B1_19_1" index="1" speed="25.00" length="27.20" shape="96.40,125.20 123.60,125.20"/>
        <lane id=":B1_19_2" index="2" speed="25.00" length="27.20" shape="96.40,128.40 123.60,128.40"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="10.36" length="24.51" shape="96.40,128.40 103.05,129.35 107.80,132.20 110.65,136.95 111.60,143.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="4.67" shape="96.40,128.40 97.60,129.20 98.00,130.00 97.60,130.80 96.40,131.60"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.55" width="3.20" shape="100.40,143.60 103.60,143.60 106.80,143.60 110.00,143.60 113.20,143.60 116.40,143.60 119.60,143.60 123.60,139.60 123.60,136.40 123.60,133.20 123.60,130.00 123.60,126.80 123.60,123.60 123.60,120.40 119.60,116.40 116.40,116.40 113.20,116.40 110.00,116.40 106.80,116.40 103.60,116.40 100.40,116.40 96.40,120.40 96.40,123.60 96.40,126.80 96.40,130.00 96.40,133.20 96.40,136.40 96.40,139.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="25.00" length="27.20" shape="123.60,268.00 96.40,268.00"/>
        <lane id=":B2_0_1" index="1" speed="25.00" length="27.20" shape="123.60,264.80 96.40,264.80"/>
        <lane id=":B2_0_2" index="2" speed="25.00" length="27.20" shape="123.60,261.60 96.40,261.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="10.88" length="6.03" shape="123.60,261.60 117.62,260.89"/>
        <lane id=":B2_3_1" index="1" speed="10.36" length="5.01" shape="123.60,261.60 118.64,260.89"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="3.65" length="1.44" shape="123.60,261.60 122.40,260.80"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="10.88" length="21.12" shape="117.62,260.89 115.55,260.65 109.80,257.80 106.35,253.05 105.20,246.40"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="10.36" length="19.50" shape="118.64,260.89 116.95,260.65 112.20,257.80 109.35,253.05 108.40,246.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="3.65" length="3.23" shape="122.40,260.80 122.00,260.00 122.40,259.20 123.60,258.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="118.00,246.40 118.35,248.85 119.40,250.60 121.15,251.65 123.60,252.00"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="11.36" length="29.67" shape="114.80,246.40 113.65,254.45 110.20,260.20 104.45,263.65 96.40,264.80"/>
        <lane id=":B2_7_1" index="1" speed="10.36" length="24.51" shape="111.60,246.40 110.65,253.05 107.80,257.80 103.05,260.65 96.40,261.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="4.67" shape="111.60,246.40 110.80,247.60 110.00,248.00 109.20,247.60 108.40,246.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" shape="96.40,252.00 98.85,251.65 100.60,250.60 101.65,248.85 102.00,246.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="25.00" length="27.20" shape="96.40,252.00 123.60,252.00"/>
        <lane id=":B2_11_1" index="1" speed="25.00" length="27.20" shape="96.40,255.20 123.60,255.20"/>
        <lane id=":B2_11_2" index="2" speed="25.00" length="27.20" shape="96.40,258.40 123.60,258.40"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" shape="96.40,258.40 97.60,259.20"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="3.65" length="3.23" shape="97.60,259.20 98.00,260.00 97.60,260.80 96.40,261.60"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="123.60,269.60 123.60,266.40 123.60,263.20 123.60,260.00 123.60,256.80 123.60,253.60 123.60,250.40 119.60,246.40 116.40,246.40 113.20,246.40 110.00,246.40 106.80,246.40 103.60,246.40 100.40,246.40 96.40,250.40 96.40,253.60 96.40,256.80 96.40,260.00 96.40,263.20 96.40,266.40 96.40,269.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="212.00,13.60 211.65,11.15 210.60,9.40 208.85,8.35 206.40,8.00"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="11.36" length="29.67" shape="215.20,13.60 216.35,5.55 219.80,-0.20 225.55,-3.65 233.60,-4.80"/>
        <lane id=":C0_1_1" index="1" speed="10.36" length="24.51" shape="218.40,13.60 219.35,6.95 222.20,2.20 226.95,-0.65 233.60,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="3.65" length="4.67" shape="218.40,13.60 219.20,12.40 220.00,12.00 220.80,12.40 221.60,13.60"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" shape="233.60,8.00 231.15,8.35 229.40,9.40 228.35,11.15 228.00,13.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="25.00" length="27.20" shape="233.60,8.00 206.40,8.00"/>
        <lane id=":C0_5_1" index="1" speed="25.00" length="27.20" shape="233.60,4.80 206.40,4.80"/>
        <lane id=":C0_5_2" index="2" speed="25.00" length="27.20" shape="233.60,1.60 206.40,1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="3.65" length="1.44" shape="233.60,1.60 232.40,0.80"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="3.65" length="3.23" shape="232.40,0.80 232.00,0.00 232.40,-0.80 233.60,-1.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="25.00" length="27.20" shape="206.40,-8.00 233.60,-8.00"/>
        <lane id=":C0_9_1" index="1" speed="25.00" length="27.20" shape="206.40,-4.80 233.60,-4.80"/>
        <lane id=":C0_9_2" index="2" speed="25.00" length="27.20" shape="206.40,-1.60 233.60,-1.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="10.88" length="6.03" shape="206.40,-1.60 212.38,-0.89"/>
        <lane id=":C0_12_1" index="1" speed="10.36" length="5.01" shape="206.40,-1.60 211.36,-0.89"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="3.65" length="1.44" shape="206.40,-1.60 207.60,-0.80"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="10.88" length="21.12" shape="212.38,-0.89 214.45,-0.65 220.20,2.20 223.65,6.95 224.80,13.60"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="10.36" length="19.50" shape="211.36,-0.89 213.05,-0.65 217.80,2.20 220.65,6.95 221.60,13.60"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="3.65" length="3.23" shape="207.60,-0.80 208.00,0.00 207.60,0.80 206.40,1.60"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="210.40,13.60 213.60,13.60 216.80,13.60 220.00,13.60 223.20,13.60 226.40,13.60 229.60,13.60 233.60,9.60 233.60,6.40 233.60,3.20 233.60,0.00 233.60,-3.20 233.60,-6.40 233.60,-9.60 206.40,-9.60 206.40,-6.40 206.40,-3.20 206.40,0.00 206.40,3.20 206.40,6.40 206.40,9.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="212.00,143.60 211.65,141.15 210.60,139.40 208.85,138.35 206.40,138.00"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="25.00" length="27.20" shape="212.00,143.60 212.00,116.40"/>
        <lane id=":C1_1_1" index="1" speed="25.00" length="27.20" shape="215.20,143.60 215.20,116.40"/>
        <lane id=":C1_1_2" index="2" speed="25.00" length="27.20" shape="218.40,143.60 218.40,116.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="10.36" length="5.01" shape="218.40,143.60 219.11,138.64"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="3.65" length="1.44" shape="218.40,143.60 219.20,142.40"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="10.36" length="19.50" shape="219.11,138.64 219.35,136.95 222.20,132.20 226.95,129.35 233.60,128.40"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="3.65" length="3.23" shape="219.20,142.40 220.00,142.00 220.80,142.40 221.60,143.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="233.60,138.00 231.15,138.35 229.40,139.40 228.35,141.15 228.00,143.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="25.00" length="27.20" shape="233.60,138.00 206.40,138.00"/>
        <lane id=":C1_7_1" index="1" speed="25.00" length="27.20" shape="233.60,134.80 206.40,134.80"/>
        <lane id=":C1_7_2" index="2" speed="25.00" length="27.20" shape="233.60,131.60 206.40,131.60"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="10.36" length="24.51" shape="233.60,131.60 226.95,130.65 222.20,127.80 219.35,123.05 218.40,116.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="3.65" length="4.67" shape="233.60,131.60 232.40,130.80 232.00,130.00 232.40,129.20 233.60,128.40"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="228.00,116.40 228.35,118.85 229.40,120.60 231.15,121.65 233.60,122.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="25.00" length="27.20" shape="228.00,116.40 228.00,143.60"/>
        <lane id=":C1_13_1" index="1" speed="25.00" length="27.20" shape="224.80,116.40 224.80,143.60"/>
        <lane id=":C1_13_2" index="2" speed="25.00" length="27.20" shape="221.60,116.40 221.60,143.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="10.36" length="5.01" shape="221.60,116.40 220.89,121.36"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="3.65" length="1.44" shape="221.60,116.40 220.80,117.60"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="10.36" length="19.50" shape="220.89,121.36 220.65,123.05 217.80,127.80 213.05,130.65 206.40,131.60"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="3.65" length="3.23" shape="220.80,117.60 220.00,118.00 219.20,117.60 218.40,116.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="6.51" length="9.03" shape="206.40,122.00 208.85,121.65 210.60,120.60 211.65,118.85 212.00,116.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="25.00" length="27.20" shape="206.40,122.00 233.60,122.00"/>
        <lane id=":C1_19_1" index="1" speed="25.00" length="27.20" shape="206.40,125.20 233.60,125.20"/>
        <lane id=":C1_19_2" index="2" speed="25.00" length="27.20" shape="206.40,128.40 233.60,128.40"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="10.36" length="24.51" shape="206.40,128.40 213.05,129.35 217.80,132.20 220.65,136.95 221.60,143.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="4.67" shape="206.40,128.40 207.60,129.20 208.00,130.00 207.60,130.80 206.40,131.60"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.55" width="3.20" shape="210.40,143.60 213.60,143.60 216.80,143.60 220.00,143.60 223.20,143.60 226.40,143.60 229.60,143.60 233.60,139.60 233.60,136.40 233.60,133.20 233.60,130.00 233.60,126.80 233.60,123.60 233.60,120.40 229.60,116.40 226.40,116.40 223.20,116.40 220.00,116.40 216.80,116.40 213.60,116.40 210.40,116.40 206.40,120.40 206.40,123.60 206.40,126.80 206.40,130.00 206.40,133.20 206.40,136.40 206.40,139.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="25.00" length="27.20" shape="233.60,268.00 206.40,268.00"/>
        <lane id=":C2_0_1" index="1" speed="25.00" length="27.20" shape="233.60,264.80 206.40,264.80"/>
        <lane id=":C2_0_2" index="2" speed="25.00" length="27.20" shape="233.60,261.60 206.40,261.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="10.88" length="6.03" shape="233.60,261.60 227.62,260.89"/>
        <lane id=":C2_3_1" index="1" speed="10.36" length="5.01" shape="233.60,261.60 228.64,260.89"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="3.65" length="1.44" shape="233.60,261.60 232.40,260.80"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="10.88" length="21.12" shape="227.62,260.89 225.55,260.65 219.80,257.80 216.35,253.05 215.20,246.40"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="10.36" length="19.50" shape="228.64,260.89 226.95,260.65 222.20,257.80 219.35,253.05 218.40,246.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="3.65" length="3.23" shape="232.40,260.80 232.00,260.00 232.40,259.20 233.60,258.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="228.00,246.40 228.35,248.85 229.40,250.60 231.15,251.65 233.60,252.00"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="11.36" length="29.67" shape="224.80,246.40 223.65,254.45 220.20,260.20 214.45,263.65 206.40,264.80"/>
        <lane id=":C2_7_1" index="1" speed="10.36" length="24.51" shape="221.60,246.40 220.65,253.05 217.80,257.80 213.05,260.65 206.40,261.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="4.67" shape="221.60,246.40 220.80,247.60 220.00,248.00 219.20,247.60 218.40,246.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" shape="206.40,252.00 208.85,251.65 210.60,250.60 211.65,248.85 212.00,246.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="25.00" length="27.20" shape="206.40,252.00 233.60,252.00"/>
        <lane id=":C2_11_1" index="1" speed="25.00" length="27.20" shape="206.40,255.20 233.60,255.20"/>
        <lane id=":C2_11_2" index="2" speed="25.00" length="27.20" shape="206.40,258.40 233.60,258.40"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" shape="206.40,258.40 207.60,259.20"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="3.65" length="3.23" shape="207.60,259.20 208.00,260.00 207.60,260.80 206.40,261.60"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="233.60,269.60 233.60,266.40 233.60,263.20 233.60,260.00 233.60,256.80 233.60,253.60 233.60,250.40 229.60,246.40 226.40,246.40 223.20,246.40 220.00,246.40 216.80,246.40 213.60,246.40 210.40,246.40 206.40,250.40 206.40,253.60 206.40,256.80 206.40,260.00 206.40,263.20 206.40,266.40 206.40,269.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" shape="322.00,9.60 321.90,8.90 321.60,8.40 321.10,8.10 320.40,8.00"/>
        <lane id=":D0_0_1" index="1" speed="6.08" length="7.74" shape="325.20,9.60 324.90,7.50 324.00,6.00 322.50,5.10 320.40,4.80"/>
        <lane id=":D0_0_2" index="2" speed="7.66" length="12.90" shape="328.40,9.60 327.90,6.10 326.40,3.60 323.90,2.10 320.40,1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="11.12" length="28.38" shape="320.40,-8.00 328.10,-6.90 333.60,-3.60 336.90,1.90 338.00,9.60"/>
        <lane id=":D0_3_1" index="1" speed="10.10" length="23.22" shape="320.40,-4.80 326.70,-3.90 331.20,-1.20 333.90,3.30 334.80,9.60"/>
        <lane id=":D0_3_2" index="2" speed="8.96" length="18.06" shape="320.40,-1.60 325.30,-0.90 328.80,1.20 330.90,4.70 331.60,9.60"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.75" width="3.20" shape="320.40,9.60 323.60,9.60 326.80,9.60 330.00,9.60 333.20,9.60 336.40,9.60 339.60,9.60 320.40,-9.60 320.40,-6.40 320.40,-3.20 320.40,0.00 320.40,3.20 320.40,6.40 320.40,9.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="322.00,143.60 321.65,141.15 320.60,139.40 318.85,138.35 316.40,138.00"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="25.00" length="27.20" shape="322.00,143.60 322.00,116.40"/>
        <lane id=":D1_1_1" index="1" speed="25.00" length="27.20" shape="325.20,143.60 325.20,116.40"/>
        <lane id=":D1_1_2" index="2" speed="25.00" length="27.20" shape="328.40,143.60 328.40,116.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="3.65" length="1.44" shape="328.40,143.60 329.20,142.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="3.65" length="3.23" shape="329.20,142.40 330.00,142.00 330.80,142.40 331.60,143.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="25.00" length="27.20" shape="338.00,116.40 338.00,143.60"/>
        <lane id=":D1_5_1" index="1" speed="25.00" length="27.20" shape="334.80,116.40 334.80,143.60"/>
        <lane id=":D1_5_2" index="2" speed="25.00" length="27.20" shape="331.60,116.40 331.60,143.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="10.88" length="6.03" shape="331.60,116.40 330.89,122.38"/>
        <lane id=":D1_8_1" index="1" speed="10.36" length="5.01" shape="331.60,116.40 330.89,121.36"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="3.65" length="1.44" shape="331.60,116.40 330.80,117.60"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="10.88" length="21.12" shape="330.89,122.38 330.65,124.45 327.80,130.20 323.05,133.65 316.40,134.80"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="10.36" length="19.50" shape="330.89,121.36 330.65,123.05 327.80,127.80 323.05,130.65 316.40,131.60"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="3.65" length="3.23" shape="330.80,117.60 330.00,118.00 329.20,117.60 328.40,116.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="6.51" length="9.03" shape="316.40,122.00 318.85,121.65 320.60,120.60 321.65,118.85 322.00,116.40"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="11.36" length="29.67" shape="316.40,125.20 324.45,126.35 330.20,129.80 333.65,135.55 334.80,143.60"/>
        <lane id=":D1_12_1" index="1" speed="10.36" length="24.51" shape="316.40,128.40 323.05,129.35 327.80,132.20 330.65,136.95 331.60,143.60"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="3.65" length="4.67" shape="316.40,128.40 317.60,129.20 318.00,130.00 317.60,130.80 316.40,131.60"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.11" width="3.20" shape="320.40,143.60 323.60,143.60 326.80,143.60 330.00,143.60 333.20,143.60 336.40,143.60 339.60,143.60 339.60,116.40 336.40,116.40 333.20,116.40 330.00,116.40 326.80,116.40 323.60,116.40 320.40,116.40 316.40,120.40 316.40,123.60 316.40,126.80 316.40,130.00 316.40,133.20 316.40,136.40 316.40,139.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="11.12" length="28.38" shape="338.00,250.40 336.90,258.10 333.60,263.60 328.10,266.90 320.40,268.00"/>
        <lane id=":D2_0_1" index="1" speed="10.10" length="23.22" shape="334.80,250.40 333.90,256.70 331.20,261.20 326.70,263.90 320.40,264.80"/>
        <lane id=":D2_0_2" index="2" speed="8.96" length="18.06" shape="331.60,250.40 330.90,255.30 328.80,258.80 325.30,260.90 320.40,261.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="3.90" length="2.58" shape="320.40,252.00 321.10,251.90 321.60,251.60 321.90,251.10 322.00,250.40"/>
        <lane id=":D2_3_1" index="1" speed="6.08" length="7.74" shape="320.40,255.20 322.50,254.90 324.00,254.00 324.90,252.50 325.20,250.40"/>
        <lane id=":D2_3_2" index="2" speed="7.66" length="12.90" shape="320.40,258.40 323.90,257.90 326.40,256.40 327.90,253.90 328.40,250.40"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.75" width="3.20" shape="339.60,250.40 336.40,250.40 333.20,250.40 330.00,250.40 326.80,250.40 323.60,250.40 320.40,250.40 320.40,253.60 320.40,256.80 320.40,260.00 320.40,263.20 320.40,266.40 320.40,269.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="25.00" length="106.80" shape="8.00,9.60 8.00,116.40"/>
        <lane id="A0A1_1" index="1" speed="25.00" length="106.80" shape="4.80,9.60 4.80,116.40"/>
        <lane id="A0A1_2" index="2" speed="25.00" length="106.80" shape="1.60,9.60 1.60,116.40"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="25.00" length="86.80" shape="9.60,-8.00 96.40,-8.00"/>
        <lane id="A0B0_1" index="1" speed="25.00" length="86.80" shape="9.60,-4.80 96.40,-4.80"/>
        <lane id="A0B0_2" index="2" speed="25.00" length="86.80" shape="9.60,-1.60 96.40,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="25.00" length="106.80" shape="-8.00,116.40 -8.00,9.60"/>
        <lane id="A1A0_1" index="1" speed="25.00" length="106.80" shape="-4.80,116.40 -4.80,9.60"/>
        <lane id="A1A0_2" index="2" speed="25.00" length="106.80" shape="-1.60,116.40 -1.60,9.60"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="25.00" length="106.80" shape="8.00,143.60 8.00,250.40"/>
        <lane id="A1A2_1" index="1" speed="25.00" length="106.80" shape="4.80,143.60 4.80,250.40"/>
        <lane id="A1A2_2" index="2" speed="25.00" length="106.80" shape="1.60,143.60 1.60,250.40"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="25.00" length="82.80" shape="13.60,122.00 96.40,122.00"/>
        <lane id="A1B1_1" index="1" speed="25.00" length="82.80" shape="13.60,125.20 96.40,125.20"/>
        <lane id="A1B1_2" index="2" speed="25.00" length="82.80" shape="13.60,128.40 96.40,128.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="25.00" length="106.80" shape="-8.00,250.40 -8.00,143.60"/>
        <lane id="A2A1_1" index="1" speed="25.00" length="106.80" shape="-4.80,250.40 -4.80,143.60"/>
        <lane id="A2A1_2" index="2" speed="25.00" length="106.80" shape="-1.60,250.40 -1.60,143.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="25.00" length="86.80" shape="9.60,252.00 96.40,252.00"/>
        <lane id="A2B2_1" index="1" speed="25.00" length="86.80" shape="9.60,255.20 96.40,255.20"/>
        <lane id="A2B2_2" index="2" speed="25.00" length="86.80" shape="9.60,258.40 96.40,258.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="25.00" length="86.80" shape="96.40,8.00 9.60,8.00"/>
        <lane id="B0A0_1" index="1" speed="25.00" length="86.80" shape="96.40,4.80 9.60,4.80"/>
        <lane id="B0A0_2" index="2" speed="25.00" length="86.80" shape="96.40,1.60 9.60,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="25.00" length="102.80" shape="118.00,13.60 118.00,116.40"/>
        <lane id="B0B1_1" index="1" speed="25.00" length="102.80" shape="114.80,13.60 114.80,116.40"/>
        <lane id="B0B1_2" index="2" speed="25.00" length="102.80" shape="111.60,13.60 111.60,116.40"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="25.00" length="82.80" shape="123.60,-8.00 206.40,-8.00"/>
        <lane id="B0C0_1" index="1" speed="25.00" length="82.80" shape="123.60,-4.80 206.40,-4.80"/>
        <lane id="B0C0_2" index="2" speed="25.00" length="82.80" shape="123.60,-1.60 206.40,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="25.00" length="82.80" shape="96.40,138.00 13.60,138.00"/>
        <lane id="B1A1_1" index="1" speed="25.00" length="82.80" shape="96.40,134.80 13.60,134.80"/>
        <lane id="B1A1_2" index="2" speed="25.00" length="82.80" shape="96.40,131.60 13.60,131.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="25.00" length="102.80" shape="102.00,116.40 102.00,13.60"/>
        <lane id="B1B0_1" index="1" speed="25.00" length="102.80" shape="105.20,116.40 105.20,13.60"/>
        <lane id="B1B0_2" index="2" speed="25.00" length="102.80" shape="108.40,116.40 108.40,13.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="25.00" length="102.80" shape="118.00,143.60 118.00,246.40"/>
        <lane id="B1B2_1" index="1" speed="25.00" length="102.80" shape="114.80,143.60 114.80,246.40"/>
        <lane id="B1B2_2" index="2" speed="25.00" length="102.80" shape="111.60,143.60 111.60,246.40"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="25.00" length="82.80" shape="123.60,122.00 206.40,122.00"/>
        <lane id="B1C1_1" index="1" speed="25.00" length="82.80" shape="123.60,125.20 206.40,125.20"/>
        <lane id="B1C1_2" index="2" speed="25.00" length="82.80" shape="123.60,128.40 206.40,128.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="25.00" length="86.80" shape="96.40,268.00 9.60,268.00"/>
        <lane id="B2A2_1" index="1" speed="25.00" length="86.80" shape="96.40,264.80 9.60,264.80"/>
        <lane id="B2A2_2" index="2" speed="25.00" length="86.80" shape="96.40,261.60 9.60,261.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="25.00" length="102.80" shape="102.00,246.40 102.00,143.60"/>
        <lane id="B2B1_1" index="1" speed="25.00" length="102.80" shape="105.20,246.40 105.20,143.60"/>
        <lane id="B2B1_2" index="2" speed="25.00" length="102.80" shape="108.40,246.40 108.40,143.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="25.00" length="82.80" shape="123.60,252.00 206.40,252.00"/>
        <lane id="B2C2_1" index="1" speed="25.00" length="82.80" shape="123.60,255.20 206.40,255.20"/>
        <lane id="B2C2_2" index="2" speed="25.00" length="82.80" shape="123.60,258.40 206.40,258.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="25.00" length="82.80" shape="206.40,8.00 123.60,8.00"/>
        <lane id="C0B0_1" index="1" speed="25.00" length="82.80" shape="206.40,4.80 123.60,4.80"/>
        <lane id="C0B0_2" index="2" speed="25.00" length="82.80" shape="206.40,1.60 123.60,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="25.00" length="102.80" shape="228.00,13.60 228.00,116.40"/>
        <lane id="C0C1_1" index="1" speed="25.00" length="102.80" shape="224.80,13.60 224.80,116.40"/>
        <lane id="C0C1_2" index="2" speed="25.00" length="102.80" shape="221.60,13.60 221.60,116.40"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="25.00" length="86.80" shape="233.60,-8.00 320.40,-8.00"/>
        <lane id="C0D0_1" index="1" speed="25.00" length="86.80" shape="233.60,-4.80 320.40,-4.80"/>
        <lane id="C0D0_2" index="2" speed="25.00" length="86.80" shape="233.60,-1.60 320.40,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="25.00" length="82.80" shape="206.40,138.00 123.60,138.00"/>
        <lane id="C1B1_1" index="1" speed="25.00" length="82.80" shape="206.40,134.80 123.60,134.80"/>
        <lane id="C1B1_2" index="2" speed="25.00" length="82.80" shape="206.40,131.60 123.60,131.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="25.00" length="102.80" shape="212.00,116.40 212.00,13.60"/>
        <lane id="C1C0_1" index="1" speed="25.00" length="102.80" shape="215.20,116.40 215.20,13.60"/>
        <lane id="C1C0_2" index="2" speed="25.00" length="102.80" shape="218.40,116.40 218.40,13.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="25.00" length="102.80" shape="228.00,143.60 228.00,246.40"/>
        <lane id="C1C2_1" index="1" speed="25.00" length="102.80" shape="224.80,143.60 224.80,246.40"/>
        <lane id="C1C2_2" index="2" speed="25.00" length="102.80" shape="221.60,143.60 221.60,246.40"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="25.00" length="82.80" shape="233.60,122.00 316.40,122.00"/>
        <lane id="C1D1_1" index="1" speed="25.00" length="82.80" shape="233.60,125.20 316.40,125.20"/>
        <lane id="C1D1_2" index="2" speed="25.00" length="82.80" shape="233.60,128.40 316.40,128.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="25.00" length="82.80" shape="206.40,268.00 123.60,268.00"/>
        <lane id="C2B2_1" index="1" speed="25.00" length="82.80" shape="206.40,264.80 123.60,264.80"/>
        <lane id="C2B2_2" index="2" speed="25.00" length="82.80" shape="206.40,261.60 123.60,261.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="25.00" length="102.80" shape="212.00,246.40 212.00,143.60"/>
        <lane id="C2C1_1" index="1" speed="25.00" length="102.80" shape="215.20,246.40 215.20,143.60"/>
        <lane id="C2C1_2" index="2" speed="25.00" length="102.80" shape="218.40,246.40 218.40,143.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="25.00" length="86.80" shape="233.60,252.00 320.40,252.00"/>
        <lane id="C2D2_1" index="1" speed="25.00" length="86.80" shape="233.60,255.20 320.40,255.20"/>
        <lane id="C2D2_2" index="2" speed="25.00" length="86.80" shape="233.60,258.40 320.40,258.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="25.00" length="86.80" shape="320.40,8.00 233.60,8.00"/>
        <lane id="D0C0_1" index="1" speed="25.00" length="86.80" shape="320.40,4.80 233.60,4.80"/>
        <lane id="D0C0_2" index="2" speed="25.00" length="86.80" shape="320.40,1.60 233.60,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="25.00" length="106.80" shape="338.00,9.60 338.00,116.40"/>
        <lane id="D0D1_1" index="1" speed="25.00" length="106.80" shape="334.80,9.60 334.80,116.40"/>
        <lane id="D0D1_2" index="2" speed="25.00" length="106.80" shape="331.60,9.60 331.60,116.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="25.00" length="82.80" shape="316.40,138.00 233.60,138.00"/>
        <lane id="D1C1_1" index="1" speed="25.00" length="82.80" shape="316.40,134.80 233.60,134.80"/>
        <lane id="D1C1_2" index="2" speed="25.00" length="82.80" shape="316.40,131.60 233.60,131.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="25.00" length="106.80" shape="322.00,116.40 322.00,9.60"/>
        <lane id="D1D0_1" index="1" speed="25.00" length="106.80" shape="325.20,116.40 325.20,9.60"/>
        <lane id="D1D0_2" index="2" speed="25.00" length="106.80" shape="328.40,116.40 328.40,9.60"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="25.00" length="106.80" shape="338.00,143.60 338.00,250.40"/>
        <lane id="D1D2_1" index="1" speed="25.00" length="106.80" shape="334.80,143.60 334.80,250.40"/>
        <lane id="D1D2_2" index="2" speed="25.00" length="106.80" shape="331.60,143.60 331.60,250.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="25.00" length="86.80" shape="320.40,268.00 233.60,268.00"/>
        <lane id="D2C2_1" index="1" speed="25.00" length="86.80" shape="320.40,264.80 233.60,264.80"/>
        <lane id="D2C2_2" index="2" speed="25.00" length="86.80" shape="320.40,261.60 233.60,261.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="25.00" length="106.80" shape="322.00,250.40 322.00,143.60"/>
        <lane id="D2D1_1" index="1" speed="25.00" length="106.80" shape="325.20,250.40 325.20,143.60"/>
        <lane id="D2D1_2" index="2" speed="25.00" length="106.80" shape="328.40,250.40 328.40,143.60"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2" shape="-9.60,9.60 9.60,9.60 9.60,-9.60 3.73,-9.07 -1.07,-7.47 -4.80,-4.80 -7.47,-1.07 -9.07,3.73">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="130.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_15_0 :A1_16_0 :A1_17_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_11_2 :A1_18_0" shape="-9.60,143.60 9.60,143.60 10.04,141.38 10.60,140.60 11.38,140.04 12.38,139.71 13.60,139.60 13.60,120.40 11.38,119.96 10.60,119.40 10.04,118.62 9.71,117.62 9.60,116.40 -9.60,116.40">
        <request index="0"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="1"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="2"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="3"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="4"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="5"  response="011100000000000" foes="011100000000000" cont="1"/>
        <request index="6"  response="011100000000000" foes="011100000000000" cont="0"/>
        <request index="7"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="8"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="9"  response="000000000011000" foes="000000000011000" cont="0"/>
        <request index="10" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="11" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000110000111" foes="000000110000111" cont="1"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="260.00" incLanes="B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_3_0 :A2_3_1 :A2_3_2" shape="9.60,269.60 9.60,250.40 -9.60,250.40 -9.07,256.27 -7.47,261.07 -4.80,264.80 -1.07,267.47 3.73,269.07">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="110.00" y="0.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 A0B0_0 A0B0_1 A0B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_5_2 :B0_15_0 :B0_9_0 :B0_9_1 :B0_9_2 :B0_16_0 :B0_17_0 :B0_18_0" shape="100.40,13.60 119.60,13.60 120.04,11.38 120.60,10.60 121.38,10.04 122.38,9.71 123.60,9.60 123.60,-9.60 96.40,-9.60 96.40,9.60 98.62,10.04 99.40,10.60 99.96,11.38 100.29,12.38">
        <request index="0"  response="000000011100000" foes="000000011100000" cont="0"/>
        <request index="1"  response="011111011100000" foes="011111111100000" cont="0"/>
        <request index="2"  response="011111011100000" foes="011111111100000" cont="0"/>
        <request index="3"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="6"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="7"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="8"  response="000111000000110" foes="000111000000110" cont="1"/>
        <request index="9"  response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="10" response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="11" response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="12" response="000000011100000" foes="000000011101110" cont="1"/>
        <request index="13" response="000000011100000" foes="000000011101110" cont="1"/>
        <request index="14" response="000000011100000" foes="000000011100000" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="110.00" y="130.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_24_0 :B1_25_0 :B1_6_0 :B1_7_0 :B1_7_1 :B1_7_2 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_26_0 :B1_27_0 :B1_18_0 :B1_19_0 :B1_19_1 :B1_19_2 :B1_22_0 :B1_23_0" shape="100.40,143.60 119.60,143.60 120.04,141.38 120.60,140.60 121.38,140.04 122.38,139.71 123.60,139.60 123.60,120.40 121.38,119.96 120.60,119.40 120.04,118.62 119.71,117.62 119.60,116.40 100.40,116.40 99.96,118.62 99.40,119.40 98.62,119.96 97.62,120.29 96.40,120.40 96.40,139.60 98.62,140.04 99.40,140.60 99.96,141.38 100.29,142.38">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="000000001110000000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="0"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="000000000000000000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="0"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="110.00" y="260.00" incLanes="C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_15_0 :B2_16_0 :B2_17_0 :B2_6_0 :B2_7_0 :B2_7_1 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_11_2 :B2_18_0" shape="123.60,269.60 123.60,250.40 121.38,249.96 120.60,249.40 120.04,248.62 119.71,247.62 119.60,246.40 100.40,246.40 99.96,248.62 99.40,249.40 98.62,249.96 97.62,250.29 96.40,250.40 96.40,269.60">
        <request index="0"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="1"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="2"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="3"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="4"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="5"  response="011100000000000" foes="011100000000000" cont="1"/>
        <request index="6"  response="011100000000000" foes="011100000000000" cont="0"/>
        <request index="7"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="8"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="9"  response="000000000011000" foes="000000000011000" cont="0"/>
        <request index="10" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="11" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000110000111" foes="000000110000111" cont="1"/>
    </junction>
    <junction id="C0" type="priority" x="220.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 B0C0_0 B0C0_1 B0C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_5_2 :C0_15_0 :C0_9_0 :C0_9_1 :C0_9_2 :C0_16_0 :C0_17_0 :C0_18_0" shape="210.40,13.60 229.60,13.60 230.04,11.38 230.60,10.60 231.38,10.04 232.38,9.71 233.60,9.60 233.60,-9.60 206.40,-9.60 206.40,9.60 208.62,10.04 209.40,10.60 209.96,11.38 210.29,12.38">
        <request index="0"  response="000000011100000" foes="000000011100000" cont="0"/>
        <request index="1"  response="011111011100000" foes="011111111100000" cont="0"/>
        <request index="2"  response="011111011100000" foes="011111111100000" cont="0"/>
        <request index="3"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="6"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="7"  response="000000000000000" foes="111000000000111" cont="0"/>
        <request index="8"  response="000111000000110" foes="000111000000110" cont="1"/>
        <request index="9"  response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="10" response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="11" response="000000000000000" foes="000000100000110" cont="0"/>
        <request index="12" response="000000011100000" foes="000000011101110" cont="1"/>
        <request index="13" response="000000011100000" foes="000000011101110" cont="1"/>
        <request index="14" response="000000011100000" foes="000000011100000" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="220.00" y="130.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_1_2 :C1_24_0 :C1_25_0 :C1_6_0 :C1_7_0 :C1_7_1 :C1_7_2 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_13_2 :C1_26_0 :C1_27_0 :C1_18_0 :C1_19_0 :C1_19_1 :C1_19_2 :C1_22_0 :C1_23_0" shape="210.40,143.60 229.60,143.60 230.04,141.38 230.60,140.60 231.38,140.04 232.38,139.71 233.60,139.60 233.60,120.40 231.38,119.96 230.60,119.40 230.04,118.62 229.71,117.62 229.60,116.40 210.40,116.40 209.96,118.62 209.40,119.40 208.62,119.96 207.62,120.29 206.40,120.40 206.40,139.60 208.62,140.04 209.40,140.60 209.96,141.38 210.29,142.38">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="000000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="000000001110000000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="0"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="000000000000000000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="000000000000000000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="0"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="220.00" y="260.00" incLanes="D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_15_0 :C2_16_0 :C2_17_0 :C2_6_0 :C2_7_0 :C2_7_1 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_11_2 :C2_18_0" shape="233.60,269.60 233.60,250.40 231.38,249.96 230.60,249.40 230.04,248.62 229.71,247.62 229.60,246.40 210.40,246.40 209.96,248.62 209.40,249.40 208.62,249.96 207.62,250.29 206.40,250.40 206.40,269.60">
        <request index="0"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="1"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="2"  response="000000000000000" foes="100000110000000" cont="0"/>
        <request index="3"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="4"  response="011100000000000" foes="011101110000000" cont="1"/>
        <request index="5"  response="011100000000000" foes="011100000000000" cont="1"/>
        <request index="6"  response="011100000000000" foes="011100000000000" cont="0"/>
        <request index="7"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="8"  response="011100000011111" foes="111100000011111" cont="0"/>
        <request index="9"  response="000000000011000" foes="000000000011000" cont="0"/>
        <request index="10" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="11" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000110000111" foes="000000110000111" cont="1"/>
    </junction>
    <junction id="D0" type="priority" x="330.00" y="0.00" incLanes="D1D0_0 D1D0_1 D1D0_2 C0D0_0 C0D0_1 C0D0_2" intLanes=":D0_0_0 :D0_0_1 :D0_0_2 :D0_3_0 :D0_3_1 :D0_3_2" shape="320.40,9.60 339.60,9.60 339.07,3.73 337.47,-1.07 334.80,-4.80 331.07,-7.47 326.27,-9.07 320.40,-9.60">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="330.00" y="130.00" incLanes="D2D1_0 D2D1_1 D2D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_1_2 :D1_15_0 :D1_5_0 :D1_5_1 :D1_5_2 :D1_16_0 :D1_17_0 :D1_18_0 :D1_11_0 :D1_12_0 :D1_12_1 :D1_14_0" shape="320.40,143.60 339.60,143.60 339.60,116.40 320.40,116.40 319.96,118.62 319.40,119.40 318.62,119.96 317.62,120.29 316.40,120.40 316.40,139.60 318.62,140.04 319.40,140.60 319.96,141.38 320.29,142.38">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="000000000000000" foes="011111100000000" cont="0"/>
        <request index="2"  response="000000000000000" foes="011111100000000" cont="0"/>
        <request index="3"  response="000000000000000" foes="011111100000000" cont="0"/>
        <request index="4"  response="011000011100000" foes="011000011100000" cont="1"/>
        <request index="5"  response="000000000000000" foes="011000000010000" cont="0"/>
        <request index="6"  response="000000000000000" foes="011000000010000" cont="0"/>
        <request index="7"  response="000000000000000" foes="011000000010000" cont="0"/>
        <request index="8"  response="000000000001110" foes="111000000001110" cont="1"/>
        <request index="9"  response="000000000001110" foes="111000000001110" cont="1"/>
        <request index="10" response="000000000001110" foes="000000000001110" cont="1"/>
        <request index="11" response="000000000001110" foes="000000000001110" cont="0"/>
        <request index="12" response="000001111101110" foes="000001111111110" cont="0"/>
        <request index="13" response="000001111101110" foes="000001111111110" cont="0"/>
        <request index="14" response="000001100000000" foes="000001100000000" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="330.00" y="260.00" incLanes="D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2" intLanes=":D2_0_0 :D2_0_1 :D2_0_2 :D2_3_0 :D2_3_1 :D2_3_2" shape="339.60,250.40 320.40,250.40 320.40,269.60 326.27,269.07 331.07,267.47 334.80,264.80 337.47,261.07 339.07,256.27">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>

    <junction id=":A1_15_0" type="internal" x="-0.89" y="137.62" incLanes=":A1_3_0 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_7_0 :A1_7_1 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_11_2"/>
    <junction id=":A1_16_0" type="internal" x="-0.89" y="138.64" incLanes=":A1_3_1 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_7_0 :A1_7_1 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_11_2"/>
    <junction id=":A1_17_0" type="internal" x="-0.80" y="142.40" incLanes=":A1_5_0 A0A1_0 A0A1_1 A0A1_2 B1A1_0" intLanes=":A1_6_0 :A1_11_0 :A1_11_1 :A1_11_2"/>
    <junction id=":A1_18_0" type="internal" x="0.80" y="117.60" incLanes=":A1_14_0 A2A1_0 A2A1_1 A2A1_2 B1A1_1 B1A1_2" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_7_0 :A1_7_1"/>
    <junction id=":B0_15_0" type="internal" x="122.40" y="0.80" incLanes=":B0_8_0 A0B0_0 A0B0_1 A0B0_2 B1B0_1 B1B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_9_0 :B0_9_1 :B0_9_2"/>
    <junction id=":B0_16_0" type="internal" x="102.38" y="-0.89" incLanes=":B0_12_0 C0B0_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_5_2"/>
    <junction id=":B0_17_0" type="internal" x="101.36" y="-0.89" incLanes=":B0_12_1 C0B0_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_5_2"/>
    <junction id=":B0_18_0" type="internal" x="97.60" y="-0.80" incLanes=":B0_14_0 B1B0_0 C0B0_0 C0B0_1 C0B0_2" intLanes=":B0_0_0 :B0_5_0 :B0_5_1 :B0_5_2"/>
    <junction id=":B1_24_0" type="internal" x="109.11" y="138.64" incLanes=":B1_4_0 B0B1_0 B0B1_1 B0B1_2" intLanes=":B1_7_0 :B1_7_1 :B1_7_2 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_19_0 :B1_19_1 :B1_19_2 :B1_22_0"/>
    <junction id=":B1_25_0" type="internal" x="109.20" y="142.40" incLanes=":B1_5_0 A1B1_2 B0B1_0 B0B1_1 B0B1_2 C1B1_0" intLanes=":B1_6_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_22_0"/>
    <junction id=":B1_26_0" type="internal" x="110.89" y="121.36" incLanes=":B1_16_0 B2B1_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_7_0 :B1_7_1 :B1_7_2 :B1_10_0 :B1_19_0 :B1_19_1 :B1_19_2 :B1_22_0 :B1_23_0"/>
    <junction id=":B1_27_0" type="internal" x="110.80" y="117.60" incLanes=":B1_17_0 A1B1_0 B2B1_0 B2B1_1 B2B1_2 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_10_0 :B1_18_0"/>
    <junction id=":B2_15_0" type="internal" x="117.62" y="260.89" incLanes=":B2_3_0 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_7_0 :B2_7_1 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_11_2"/>
    <junction id=":B2_16_0" type="internal" x="118.64" y="260.89" incLanes=":B2_3_1 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_7_0 :B2_7_1 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_11_2"/>
    <junction id=":B2_17_0" type="internal" x="122.40" y="260.80" incLanes=":B2_5_0 A2B2_0 A2B2_1 A2B2_2 B1B2_0" intLanes=":B2_6_0 :B2_11_0 :B2_11_1 :B2_11_2"/>
    <junction id=":B2_18_0" type="internal" x="97.60" y="259.20" incLanes=":B2_14_0 B1B2_1 B1B2_2 C2B2_0 C2B2_1 C2B2_2" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_7_0 :B2_7_1"/>
    <junction id=":C0_15_0" type="internal" x="232.40" y="0.80" incLanes=":C0_8_0 B0C0_0 B0C0_1 B0C0_2 C1C0_1 C1C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_9_0 :C0_9_1 :C0_9_2"/>
    <junction id=":C0_16_0" type="internal" x="212.38" y="-0.89" incLanes=":C0_12_0 D0C0_0 D0C0_1 D0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_5_2"/>
    <junction id=":C0_17_0" type="internal" x="211.36" y="-0.89" incLanes=":C0_12_1 D0C0_0 D0C0_1 D0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_5_2"/>
    <junction id=":C0_18_0" type="internal" x="207.60" y="-0.80" incLanes=":C0_14_0 C1C0_0 D0C0_0 D0C0_1 D0C0_2" intLanes=":C0_0_0 :C0_5_0 :C0_5_1 :C0_5_2"/>
    <junction id=":C1_24_0" type="internal" x="219.11" y="138.64" incLanes=":C1_4_0 C0C1_0 C0C1_1 C0C1_2" intLanes=":C1_7_0 :C1_7_1 :C1_7_2 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_13_2 :C1_19_0 :C1_19_1 :C1_19_2 :C1_22_0"/>
    <junction id=":C1_25_0" type="internal" x="219.20" y="142.40" incLanes=":C1_5_0 B1C1_2 C0C1_0 C0C1_1 C0C1_2 D1C1_0" intLanes=":C1_6_0 :C1_13_0 :C1_13_1 :C1_13_2 :C1_22_0"/>
    <junction id=":C1_26_0" type="internal" x="220.89" y="121.36" incLanes=":C1_16_0 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_1_2 :C1_7_0 :C1_7_1 :C1_7_2 :C1_10_0 :C1_19_0 :C1_19_1 :C1_19_2 :C1_22_0 :C1_23_0"/>
    <junction id=":C1_27_0" type="internal" x="220.80" y="117.60" incLanes=":C1_17_0 B1C1_0 C2C1_0 C2C1_1 C2C1_2 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_1_2 :C1_10_0 :C1_18_0"/>
    <junction id=":C2_15_0" type="internal" x="227.62" y="260.89" incLanes=":C2_3_0 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_7_0 :C2_7_1 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_11_2"/>
    <junction id=":C2_16_0" type="internal" x="228.64" y="260.89" incLanes=":C2_3_1 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_7_0 :C2_7_1 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_11_2"/>
    <junction id=":C2_17_0" type="internal" x="232.40" y="260.80" incLanes=":C2_5_0 B2C2_0 B2C2_1 B2C2_2 C1C2_0" intLanes=":C2_6_0 :C2_11_0 :C2_11_1 :C2_11_2"/>
    <junction id=":C2_18_0" type="internal" x="207.60" y="259.20" incLanes=":C2_14_0 C1C2_1 C1C2_2 D2C2_0 D2C2_1 D2C2_2" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_7_0 :C2_7_1"/>
    <junction id=":D1_15_0" type="internal" x="329.20" y="142.40" incLanes=":D1_4_0 C1D1_1 C1D1_2 D0D1_0 D0D1_1 D0D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_5_2 :D1_12_0 :D1_12_1"/>
    <junction id=":D1_16_0" type="internal" x="330.89" y="122.38" incLanes=":D1_8_0 D2D1_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_1_2 :D1_12_0 :D1_12_1 :D1_14_0"/>
    <junction id=":D1_17_0" type="internal" x="330.89" y="121.36" incLanes=":D1_8_1 D2D1_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_1_2 :D1_12_0 :D1_12_1 :D1_14_0"/>
    <junction id=":D1_18_0" type="internal" x="330.80" y="117.60" incLanes=":D1_10_0 C1D1_0 D2D1_0 D2D1_1 D2D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_1_2 :D1_11_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_11_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_11_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_11_2" dir="s" state="M"/>
    <connection from="A0A1" to="A1A0" fromLane="2" toLane="2" via=":A1_14_0" dir="t" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_9_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_9_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_9_2" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="1" via=":B0_12_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_12_1" dir="l" state="m"/>
    <connection from="A0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_14_0" dir="t" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_0_2" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_3_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_1" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_2" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_18_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_19_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_19_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_19_2" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_22_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_23_0" dir="t" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_0_2" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_1" dir="l" state="m"/>
    <connection from="A2A1" to="A1A2" fromLane="2" toLane="2" via=":A1_5_0" dir="t" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_10_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_11_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_11_1" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_11_2" dir="s" state="M"/>
    <connection from="A2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_14_0" dir="t" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_3_1" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_3_2" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_13_2" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_16_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1B0" fromLane="2" toLane="2" via=":B1_17_0" dir="t" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_9_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_9_1" dir="s" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_9_2" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="1" via=":C0_12_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_12_1" dir="l" state="m"/>
    <connection from="B0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_14_0" dir="t" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_7_1" dir="l" state="m"/>
    <connection from="B1A1" to="A1B1" fromLane="2" toLane="2" via=":A1_9_0" dir="t" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_1_1" dir="l" state="m"/>
    <connection from="B1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_3_0" dir="t" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_7_1" dir="l" state="m"/>
    <connection from="B1B2" to="B2B1" fromLane="2" toLane="2" via=":B2_9_0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_18_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_19_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_19_1" dir="s" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_19_2" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_22_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_23_0" dir="t" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_0_2" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_2" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_4_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B2" fromLane="2" toLane="2" via=":B1_5_0" dir="t" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_10_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_11_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_11_1" dir="s" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_11_2" dir="s" state="M"/>
    <connection from="B2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_14_0" dir="t" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_2" dir="s" state="M"/>
    <connection from="C0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_8_0" dir="t" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_13_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_13_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_13_2" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_16_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C0" fromLane="2" toLane="2" via=":C1_17_0" dir="t" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_3_1" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_3_2" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_7_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_7_2" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_10_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_11_0" dir="t" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_1_1" dir="l" state="m"/>
    <connection from="C1C0" to="C0C1" fromLane="2" toLane="2" via=":C0_3_0" dir="t" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_7_1" dir="l" state="m"/>
    <connection from="C1C2" to="C2C1" fromLane="2" toLane="2" via=":C2_9_0" dir="t" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_11_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_12_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_12_1" dir="l" state="m"/>
    <connection from="C1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_14_0" dir="t" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_0_2" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_3_1" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_5_0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_2" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_4_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C2" fromLane="2" toLane="2" via=":C1_5_0" dir="t" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" dir="r" state="M"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_1" dir="r" state="M"/>
    <connection from="C2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_3_2" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" dir="s" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_5_2" dir="s" state="M"/>
    <connection from="D0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_8_0" dir="t" state="m"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_5_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="2" toLane="2" via=":D1_5_2" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="1" via=":D1_8_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_8_1" dir="l" state="m"/>
    <connection from="D0D1" to="D1D0" fromLane="2" toLane="2" via=":D1_10_0" dir="t" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_7_1" dir="s" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_7_2" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_10_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_11_0" dir="t" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" dir="r" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="2" toLane="2" via=":D0_0_2" dir="r" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="l" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_1" dir="l" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_0_2" dir="l" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_1" dir="s" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_0_2" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_3_1" dir="l" state="m"/>
    <connection from="D2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_5_0" dir="t" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="2" toLane="2" via=":D1_1_2" dir="s" state="M"/>
    <connection from="D2D1" to="D1D2" fromLane="2" toLane="2" via=":D1_4_0" dir="t" state="m"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="1" toLane="2" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="2" via=":A1_17_0" dir="t" state="m"/>
    <connection from=":A1_17" to="A1A2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_14" to="A1A0" fromLane="0" toLane="2" via=":A1_18_0" dir="t" state="m"/>
    <connection from=":A1_18" to="A1A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="2" via=":B0_15_0" dir="t" state="m"/>
    <connection from=":B0_15" to="B0C0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0_9" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0B1" fromLane="1" toLane="2" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_14" to="B0A0" fromLane="0" toLane="2" via=":B0_18_0" dir="t" state="m"/>
    <connection from=":B0_18" to="B0A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="2" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="2" via=":B1_25_0" dir="t" state="m"/>
    <connection from=":B1_25" to="B1B2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_6" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_10" to="B1B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="2" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="2" via=":B1_27_0" dir="t" state="m"/>
    <connection from=":B1_27" to="B1B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_19" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_19" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_19" to="B1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_22" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_23" to="B1A1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="1" toLane="2" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="2" via=":B2_17_0" dir="t" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_7" to="B2A2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="2" via=":B2_18_0" dir="t" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="2" via=":C0_15_0" dir="t" state="m"/>
    <connection from=":C0_15" to="C0D0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C0_9" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0D0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_12" to="C0C1" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0C1" fromLane="1" toLane="2" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_14" to="C0B0" fromLane="0" toLane="2" via=":C0_18_0" dir="t" state="m"/>
    <connection from=":C0_18" to="C0B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="2" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="2" via=":C1_25_0" dir="t" state="m"/>
    <connection from=":C1_25" to="C1C2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="2" via=":C1_26_0" dir="l" state="m"/>
    <connection from=":C1_26" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="2" via=":C1_27_0" dir="t" state="m"/>
    <connection from=":C1_27" to="C1C0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C1_18" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_19" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_19" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_19" to="C1D1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_22" to="C1C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_23" to="C1B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="1" toLane="2" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_5" to="C2D2" fromLane="0" toLane="2" via=":C2_17_0" dir="t" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="2" via=":C2_18_0" dir="t" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="2" via=":D1_15_0" dir="t" state="m"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="1" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_10" to="D1D0" fromLane="0" toLane="2" via=":D1_18_0" dir="t" state="m"/>
    <connection from=":D1_18" to="D1D0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":D1_11" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_12" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="2" toLane="2" dir="r" state="M"/>

    <connection from=":A0_w0" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
