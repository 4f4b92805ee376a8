<?xml version="1.0" encoding="UTF-8"?>
<!-- Surrounding traffic for the sudden stop (load with highway_lead.rou.xml):
     cars at 26-28 m/s in the right (0) and left (2) lanes beside and just
     ahead of / behind the ego (ego starts at 30 m in lane 1), a follower
     behind the ego in lane 1, and a steady flow from behind. Swerving needs a
     gap in an adjacent lane. -->
<routes>
    <vType id="hwcar" vClass="passenger" length="4.5" width="1.8" maxSpeed="28.0" speedDev="0.0"
           lcKeepRight="0" lcSpeedGain="0.2"/>
    <route id="hw" edges="hw0 hw1"/>
    <vehicle id="r_ahead"  type="hwcar" route="hw" depart="0" departLane="0" departPos="70"  departSpeed="27.0"/>
    <vehicle id="r_beside" type="hwcar" route="hw" depart="0" departLane="0" departPos="36"  departSpeed="27.0"/>
    <vehicle id="r_behind" type="hwcar" route="hw" depart="0" departLane="0" departPos="8"   departSpeed="27.0"/>
    <vehicle id="l_ahead"  type="hwcar" route="hw" depart="0" departLane="2" departPos="60"  departSpeed="27.0"/>
    <vehicle id="l_beside" type="hwcar" route="hw" depart="0" departLane="2" departPos="28"  departSpeed="27.0"/>
    <vehicle id="m_behind" type="hwcar" route="hw" depart="0" departLane="1" departPos="2"   departSpeed="26.0"/>
    <flow id="f_right" type="hwcar" route="hw" begin="1" end="60" period="4" departLane="0" departSpeed="max"/>
    <flow id="f_left"  type="hwcar" route="hw" begin="2" end="60" period="4" departLane="2" departSpeed="max"/>
</routes>
