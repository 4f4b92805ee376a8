<?xml version="1.0" encoding="UTF-8"?>

<!-- SUMO 1.15 device.ssm output for ssm_follow.rou.xml on networks/highway
     (command in tests/experiments/metrics_test.cc) -->

<SSMLog>
    <conflict begin="6.10" end="20.40" ego="lead" foe="ego">
        <minTTC time="14.60" position="295.50,0.00" type="3" value="2.22"/>
        <maxDRAC time="14.60" position="295.50,0.00" type="3" value="1.73"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="6.10" end="20.40" ego="ego" foe="lead">
        <minTTC time="14.60" position="295.50,0.00" type="2" value="2.22"/>
        <maxDRAC time="14.60" position="295.50,0.00" type="2" value="1.73"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
</SSMLog>
