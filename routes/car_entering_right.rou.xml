<?xml version="1.0" encoding="UTF-8"?>
<!-- Car suddenly entering the roadway, right lane blocked (networks/car_entering):
     "blocker" (a 4.5 m car) waits at the end of the driveway "drive"; the
     scenario's move_vehicle event drives it into the right lane of m1 where it
     stops at an angle, leaving the left lane free. -->
<routes>
    <vType id="blocker_car" vClass="passenger" length="4.5" width="1.8" maxSpeed="8.0" speedDev="0"/>
    <vehicle id="blocker" type="blocker_car" depart="0" departPos="46" departSpeed="0">
        <route edges="drive m1"/>
        <stop lane="drive_0" endPos="50" duration="10000"/>
    </vehicle>
</routes>
