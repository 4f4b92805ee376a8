<?xml version="1.0" encoding="UTF-8"?>
<!-- High-density traffic approaching a turn (networks/dense_turn). The outer
     lane wc_0 is congested: 12 slow cars (6 m/s) spread from 50 m to 380 m,
     all turning right at the signal C like the ego, which never overtake
     (lcSpeedGain 0); more slow cars keep joining the outer lane behind the
     ego. The inner lane wc_1 carries sparse faster straight traffic (every
     9 s), and the cross street carries through traffic. Generated once by a
     short script (kept in the commit message); the ego is added by the runner. -->
<routes>
    <vType id="slow" vClass="passenger" length="4.5" width="1.8" maxSpeed="6.0" speedDev="0"
           lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" speedDev="0"
           lcSpeedGain="0" lcKeepRight="0"/>
    <route id="w_right" edges="wc cs"/>
    <route id="w_straight" edges="wc ce"/>
    <route id="n_south" edges="nc cs"/>
    <route id="s_north" edges="sc cn"/>
    <route id="e_west" edges="ec cw"/>
    <vehicle id="q00" type="slow" route="w_right" depart="0" departLane="0" departPos="50" departSpeed="6.0"/>
    <vehicle id="q01" type="slow" route="w_right" depart="0" departLane="0" departPos="80" departSpeed="6.0"/>
    <vehicle id="q02" type="slow" route="w_right" depart="0" departLane="0" departPos="110" departSpeed="6.0"/>
    <vehicle id="q03" type="slow" route="w_right" depart="0" departLane="0" departPos="140" departSpeed="6.0"/>
    <vehicle id="q04" type="slow" route="w_right" depart="0" departLane="0" departPos="170" departSpeed="6.0"/>
    <vehicle id="q05" type="slow" route="w_right" depart="0" departLane="0" departPos="200" departSpeed="6.0"/>
    <vehicle id="q06" type="slow" route="w_right" depart="0" departLane="0" departPos="230" departSpeed="6.0"/>
    <vehicle id="q07" type="slow" route="w_right" depart="0" departLane="0" departPos="260" departSpeed="6.0"/>
    <vehicle id="q08" type="slow" route="w_right" depart="0" departLane="0" departPos="290" departSpeed="6.0"/>
    <vehicle id="q09" type="slow" route="w_right" depart="0" departLane="0" departPos="320" departSpeed="6.0"/>
    <vehicle id="q10" type="slow" route="w_right" depart="0" departLane="0" departPos="350" departSpeed="6.0"/>
    <vehicle id="q11" type="slow" route="w_right" depart="0" departLane="0" departPos="380" departSpeed="6.0"/>
    <flow id="inner" type="car" route="w_straight" begin="0" end="80" period="9" departLane="1" departSpeed="max"/>
    <flow id="cross_s" type="car" route="n_south" begin="0" end="120" period="7" departLane="best" departSpeed="max"/>
    <flow id="cross_n" type="car" route="s_north" begin="0" end="120" period="7" departLane="best" departSpeed="max"/>
    <flow id="oncoming" type="car" route="e_west" begin="0" end="120" period="8" departLane="best" departSpeed="max"/>
    <flow id="q_tail" type="slow" route="w_right" begin="4" end="60" period="6" departLane="0" departPos="base" departSpeed="6.0"/>
</routes>
