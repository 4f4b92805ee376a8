<?xml version="1.0" encoding="UTF-8"?>

<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="<SRC>/networks/bicycle/bicycle.net.xml"/>
        <route-files value="<SRC>/routes/bicycle.rou.xml,<SRC>/routes/bicycle_adjacent.rou.xml"/>
    </input>

    <output>
        <fcd-output value="<OUT>/runs/bicycle-adjacent-sports-autonovi/fcd.xml"/>
        <collision-output value="<OUT>/runs/bicycle-adjacent-sports-autonovi/collisions.xml"/>
    </output>

    <time>
        <begin value="0"/>
        <step-length value="0.05"/>
    </time>

    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
    </processing>

    <report>
        <log value="<OUT>/runs/bicycle-adjacent-sports-autonovi/sumo.log"/>
        <duration-log.disable value="true"/>
        <no-step-log value="true"/>
    </report>

    <ssm_device>
        <device.ssm.measures value="TTC DRAC PET"/>
        <device.ssm.thresholds value="10 3 2"/>
        <device.ssm.range value="50"/>
        <device.ssm.file value="<OUT>/runs/bicycle-adjacent-sports-autonovi/ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="42"/>
    </random_number>

</configuration>
-->

<SSMLog>
    <conflict begin="0.00" end="31.05" ego="ego" foe="adj0">
        <minTTC time="19.45" position="210.45,-1.60" type="2" value="2.41"/>
        <maxDRAC time="19.30" position="209.25,-1.60" type="2" value="0.63"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="2.70" end="31.50" ego="ego" foe="bike0">
        <minTTC time="6.15" position="128.87,-4.80" type="2" value="2.45"/>
        <maxDRAC time="4.10" position="118.65,-4.80" type="2" value="1.89"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
</SSMLog>
