<?xml version="1.0" encoding="UTF-8"?>
<!-- Tiny SSM scenario on networks/highway: "ego" (25 m/s) closes on "lead"
     (10 m/s) which stops at 300 m for 20 s; "side" drives in lane 0 and never
     comes close (an NA conflict or none). Used by metrics_test to produce a
     real device.ssm log (see ssm_sample.xml, made with the command in
     metrics_test.cc). -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="27.0" speedDev="0"
           lcSpeedGain="0" lcKeepRight="0"/>
    <vehicle id="lead" type="car" depart="0" departLane="1" departPos="60" departSpeed="10.0">
        <route edges="hw0 hw1"/>
        <stop lane="hw0_1" endPos="300" duration="20"/>
    </vehicle>
    <vehicle id="ego" type="car" depart="0" departLane="1" departPos="20" departSpeed="25.0">
        <route edges="hw0 hw1"/>
    </vehicle>
    <vehicle id="side" type="car" depart="0" departLane="0" departPos="30" departSpeed="20.0">
        <route edges="hw0 hw1"/>
    </vehicle>
</routes>
