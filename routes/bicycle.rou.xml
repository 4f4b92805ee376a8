<?xml version="1.0" encoding="UTF-8"?>
<!-- Passing a bicycle (networks/bicycle): a cyclist riding at 5 m/s in the
     outer eastbound lane e0_0, 100 m ahead of the ego's start, plus light
     westbound traffic. The ego is added by the runner. -->
<routes>
    <vType id="bike" vClass="bicycle" length="1.8" width="0.65" minGap="0.5" maxSpeed="5.0"
           accel="1.2" decel="3.0" speedFactor="1.0" speedDev="0" lcSpeedGain="0" lcKeepRight="0"/>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="16.67" speedDev="0"/>
    <route id="east" edges="e0 e1"/>
    <route id="west" edges="r1 r0"/>
    <vehicle id="bike0" type="bike" route="east" depart="0" departLane="0" departPos="100" departSpeed="5.0"/>
    <vehicle id="west0" type="car" route="west" depart="0" departLane="0" departPos="50" departSpeed="13.0"/>
    <vehicle id="west1" type="car" route="west" depart="12" departLane="1" departSpeed="max"/>
</routes>
