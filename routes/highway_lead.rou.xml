<?xml version="1.0" encoding="UTF-8"?>
<!-- Sudden stop at high speed (networks/highway): the lead vehicle "lead"
     cruises at 27 m/s in the middle lane hw0_1, starting 50 m ahead of the
     ego's start (ego at 30 m, lead at 80 m: about 45 m bumper to bumper);
     the scenario's stop_vehicle event brakes it to a standstill. -->
<routes>
    <vType id="leadcar" vClass="passenger" length="4.5" width="1.8" maxSpeed="27.0" speedDev="0"
           lcStrategic="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <vehicle id="lead" type="leadcar" depart="0" departLane="1" departPos="80" departSpeed="27.0">
        <route edges="hw0 hw1"/>
    </vehicle>
</routes>
