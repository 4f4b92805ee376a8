<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bike_bicycle" vClass="bicycle"/>
    <vehicle id="bike0" type="bike_bicycle" depart="0.00" departLane="best">
        <route edges="A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bike1" type="bike_bicycle" depart="7.50" departLane="best">
        <route edges="A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bike2" type="bike_bicycle" depart="15.00" departLane="best">
        <route edges="C1D1"/>
    </vehicle>
    <vehicle id="bike3" type="bike_bicycle" depart="22.51" departLane="best">
        <route edges="C0C1 C1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bike4" type="bike_bicycle" depart="30.01" departLane="best">
        <route edges="A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bike5" type="bike_bicycle" depart="37.51" departLane="best">
        <route edges="A0A1 A1B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bike6" type="bike_bicycle" depart="45.01" departLane="best">
        <route edges="C0D0 D0D1 D1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bike7" type="bike_bicycle" depart="52.51" departLane="best">
        <route edges="D1C1 C1C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="bike8" type="bike_bicycle" depart="60.02" departLane="best">
        <route edges="B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bike9" type="bike_bicycle" depart="67.52" departLane="best">
        <route edges="D1D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bike10" type="bike_bicycle" depart="75.02" departLane="best">
        <route edges="B1C1 C1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bike11" type="bike_bicycle" depart="82.52" departLane="best">
        <route edges="C0D0 D0D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bike12" type="bike_bicycle" depart="90.02" departLane="best">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bike13" type="bike_bicycle" depart="97.52" departLane="best">
        <route edges="B2A2 A2A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bike14" type="bike_bicycle" depart="105.03" departLane="best">
        <route edges="D0D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bike15" type="bike_bicycle" depart="112.53" departLane="best">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="bike16" type="bike_bicycle" depart="120.03" departLane="best">
        <route edges="D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bike17" type="bike_bicycle" depart="127.53" departLane="best">
        <route edges="B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bike18" type="bike_bicycle" depart="135.03" departLane="best">
        <route edges="C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bike19" type="bike_bicycle" depart="142.54" departLane="best">
        <route edges="B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bike20" type="bike_bicycle" depart="150.04" departLane="best">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bike21" type="bike_bicycle" depart="157.54" departLane="best">
        <route edges="A0A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bike22" type="bike_bicycle" depart="165.04" departLane="best">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bike23" type="bike_bicycle" depart="172.54" departLane="best">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bike24" type="bike_bicycle" depart="180.05" departLane="best">
        <route edges="A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bike25" type="bike_bicycle" depart="187.55" departLane="best">
        <route edges="D0D1 D1C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="bike26" type="bike_bicycle" depart="195.05" departLane="best">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bike27" type="bike_bicycle" depart="202.55" departLane="best">
        <route edges="C1C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bike28" type="bike_bicycle" depart="210.05" departLane="best">
        <route edges="A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bike29" type="bike_bicycle" depart="217.55" departLane="best">
        <route edges="B1B0 B0B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bike30" type="bike_bicycle" depart="225.06" departLane="best">
        <route edges="D2C2"/>
    </vehicle>
    <vehicle id="bike31" type="bike_bicycle" depart="232.56" departLane="best">
        <route edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bike32" type="bike_bicycle" depart="240.06" departLane="best">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bike33" type="bike_bicycle" depart="247.56" departLane="best">
        <route edges="A0A1 A1A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="bike34" type="bike_bicycle" depart="255.06" departLane="best">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bike35" type="bike_bicycle" depart="262.57" departLane="best">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bike36" type="bike_bicycle" depart="270.07" departLane="best">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bike37" type="bike_bicycle" depart="277.57" departLane="best">
        <route edges="C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bike38" type="bike_bicycle" depart="285.07" departLane="best">
        <route edges="C0D0"/>
    </vehicle>
    <vehicle id="bike39" type="bike_bicycle" depart="292.57" departLane="best">
        <route edges="B0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bike40" type="bike_bicycle" depart="300.08" departLane="best">
        <route edges="A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bike41" type="bike_bicycle" depart="307.58" departLane="best">
        <route edges="B1B0 B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bike42" type="bike_bicycle" depart="315.08" departLane="best">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
</routes>
