<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand for networks/demo (bridge demo and bridge tests).
     Flows use probabilities, so the traffic depends on SUMO's seed (option seed).
     The ego is not in this file: the bridge adds it over TraCI. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="16.0" color="0.8,0.8,0.2"/>
    <vType id="bike" vClass="bicycle" length="1.8" width="0.65" maxSpeed="5.5" color="0.2,0.6,0.9"/>
    <vType id="ped" vClass="pedestrian" length="0.25" width="0.6" maxSpeed="1.4"/>

    <route id="r_we" edges="W_C C_E E_X"/>
    <route id="r_ew" edges="X_E E_C C_W"/>
    <route id="r_ns" edges="N_C C_S"/>
    <route id="r_sn" edges="S_C C_N"/>
    <route id="r_wn" edges="W_C C_N"/>
    <route id="r_sx" edges="S_C C_E E_X"/>
    <route id="r_esw" edges="ES_E E_C C_W"/>
    <route id="r_xes" edges="X_E E_ES"/>

    <flow id="f_we"  type="car"  route="r_we"  begin="0" end="3600" probability="0.12" departLane="best" departSpeed="max"/>
    <flow id="f_ew"  type="car"  route="r_ew"  begin="0" end="3600" probability="0.12" departLane="best" departSpeed="max"/>
    <flow id="f_ns"  type="car"  route="r_ns"  begin="0" end="3600" probability="0.05" departSpeed="max"/>
    <flow id="f_sn"  type="car"  route="r_sn"  begin="0" end="3600" probability="0.05" departSpeed="max"/>
    <flow id="f_wn"  type="car"  route="r_wn"  begin="0" end="3600" probability="0.04" departLane="best" departSpeed="max"/>
    <flow id="f_sx"  type="car"  route="r_sx"  begin="0" end="3600" probability="0.04" departSpeed="max"/>
    <flow id="f_esw" type="car"  route="r_esw" begin="0" end="3600" probability="0.04" departSpeed="max"/>
    <flow id="f_xes" type="car"  route="r_xes" begin="0" end="3600" probability="0.04" departLane="best" departSpeed="max"/>
    <flow id="f_bike_we" type="bike" route="r_we" begin="0" end="3600" probability="0.03" departLane="best"/>
    <flow id="f_bike_sn" type="bike" route="r_sn" begin="0" end="3600" probability="0.02"/>

    <personFlow id="p_ns" type="ped" begin="0" end="3600" period="20">
        <walk from="N_C" to="C_S"/>
    </personFlow>
    <personFlow id="p_we" type="ped" begin="0" end="3600" period="20">
        <walk from="W_C" to="C_E"/>
    </personFlow>
    <personFlow id="p_ew" type="ped" begin="0" end="3600" period="25">
        <walk from="E_C" to="C_N"/>
    </personFlow>
</routes>
