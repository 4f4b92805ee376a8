<?xml version="1.0" encoding="UTF-8"?>
<!-- Jaywalking pedestrian (networks/jaywalk): "jay" waits on the eastbound
     sidewalk e0_0 at x = 180 m (SUMO draws a stopped person 3 m off the
     sidewalk centre, at y = -10.4); the scenario's jaywalk event walks him
     across both directions of the road, far from any crossing. "jay_far"
     waits opposite, on the westbound sidewalk r0_0 at x = 180 m, for the
     variant crossing from the far side. Light westbound traffic. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" speedDev="0"/>
    <vType id="walker" vClass="pedestrian" length="0.3" width="0.6" maxSpeed="1.5"/>
    <vehicle id="west0" type="car" depart="0" departLane="1" departPos="20" departSpeed="12.0">
        <route edges="r1 r0"/>
    </vehicle>
    <person id="jay" type="walker" depart="0" departPos="180">
        <stop lane="e0_0" startPos="176" endPos="182" duration="10000"/>
    </person>
    <person id="jay_far" type="walker" depart="0" departPos="20">
        <stop lane="r0_0" startPos="16" endPos="22" duration="10000"/>
    </person>
</routes>
