<?xml version="1.0" encoding="UTF-8"?>
<!-- Passing a bicycle with the adjacent lane occupied (load together with
     bicycle.rou.xml): "adj0" drives at 8 m/s in the inner lane e0_1, 40 m
     ahead of the ego's start, so when the ego (12 m/s) reaches the cyclist the
     car is beside it: the ego must slow behind the bicycle until adj0 has
     passed and the inner lane is clear. adj0 never changes lanes. -->
<routes>
    <vType id="adjcar" vClass="passenger" length="4.5" width="1.8" maxSpeed="8.0" speedDev="0"
           lcStrategic="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <vehicle id="adj0" type="adjcar" depart="0" departLane="1" departPos="60" departSpeed="8.0">
        <route edges="e0 e1"/>
    </vehicle>
</routes>
