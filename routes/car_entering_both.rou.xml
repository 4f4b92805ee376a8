<?xml version="1.0" encoding="UTF-8"?>
<!-- Car suddenly entering the roadway, both lanes blocked: "blocker" is a
     7.5 m delivery van that the move_vehicle event turns across both lanes of
     m1, so the ego must stop. -->
<routes>
    <vType id="blocker_van" vClass="delivery" length="7.5" width="2.2" maxSpeed="8.0" speedDev="0"/>
    <vehicle id="blocker" type="blocker_van" depart="0" departPos="48" departSpeed="0">
        <route edges="drive m1"/>
        <stop lane="drive_0" endPos="52" duration="10000"/>
    </vehicle>
</routes>
