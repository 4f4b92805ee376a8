<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car_passenger" vClass="passenger"/>
    <vehicle id="car0" type="car_passenger" depart="0.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1"/>
    </vehicle>
    <vehicle id="car1" type="car_passenger" depart="0.75" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car2" type="car_passenger" depart="1.50" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car3" type="car_passenger" depart="2.25" departLane="best" departSpeed="max">
        <route edges="B2B1"/>
    </vehicle>
    <vehicle id="car4" type="car_passenger" depart="3.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="car5" type="car_passenger" depart="3.75" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car6" type="car_passenger" depart="4.50" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="car7" type="car_passenger" depart="5.25" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car8" type="car_passenger" depart="6.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="car9" type="car_passenger" depart="6.75" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="car10" type="car_passenger" depart="7.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car11" type="car_passenger" depart="8.25" departLane="best" departSpeed="max">
        <route edges="D1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="car12" type="car_passenger" depart="9.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="car13" type="car_passenger" depart="9.75" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="car14" type="car_passenger" depart="10.50" departLane="best" departSpeed="max">
        <route edges="B0B1"/>
    </vehicle>
    <vehicle id="car15" type="car_passenger" depart="11.25" departLane="best" departSpeed="max">
        <route edges="B2A2"/>
    </vehicle>
    <vehicle id="car16" type="car_passenger" depart="12.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car17" type="car_passenger" depart="12.75" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car18" type="car_passenger" depart="13.50" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="car19" type="car_passenger" depart="14.25" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="car20" type="car_passenger" depart="15.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car21" type="car_passenger" depart="15.75" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car22" type="car_passenger" depart="16.50" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car23" type="car_passenger" depart="17.25" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car24" type="car_passenger" depart="18.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car25" type="car_passenger" depart="18.75" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="car26" type="car_passenger" depart="19.50" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="car27" type="car_passenger" depart="20.26" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="car28" type="car_passenger" depart="21.01" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car29" type="car_passenger" depart="21.76" departLane="best" departSpeed="max">
        <route edges="C1C2"/>
    </vehicle>
    <vehicle id="car30" type="car_passenger" depart="22.51" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="car31" type="car_passenger" depart="23.26" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car32" type="car_passenger" depart="24.01" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="car33" type="car_passenger" depart="24.76" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car34" type="car_passenger" depart="25.51" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car35" type="car_passenger" depart="26.26" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D0 D0C0 C0D0"/>
    </vehicle>
    <vehicle id="car36" type="car_passenger" depart="27.01" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car37" type="car_passenger" depart="27.76" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car38" type="car_passenger" depart="28.51" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car39" type="car_passenger" depart="29.26" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car40" type="car_passenger" depart="30.01" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car41" type="car_passenger" depart="30.76" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="car42" type="car_passenger" depart="31.51" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="car43" type="car_passenger" depart="32.26" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2"/>
    </vehicle>
    <vehicle id="car44" type="car_passenger" depart="33.01" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car45" type="car_passenger" depart="33.76" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car46" type="car_passenger" depart="34.51" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="car47" type="car_passenger" depart="35.26" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car48" type="car_passenger" depart="36.01" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="car49" type="car_passenger" depart="36.76" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car50" type="car_passenger" depart="37.51" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="car51" type="car_passenger" depart="38.26" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car52" type="car_passenger" depart="39.01" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="car53" type="car_passenger" depart="39.76" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car54" type="car_passenger" depart="40.51" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car55" type="car_passenger" depart="41.26" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car56" type="car_passenger" depart="42.01" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="car57" type="car_passenger" depart="42.76" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="car58" type="car_passenger" depart="43.51" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car59" type="car_passenger" depart="44.26" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="car60" type="car_passenger" depart="45.01" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car61" type="car_passenger" depart="45.76" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="car62" type="car_passenger" depart="46.51" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="car63" type="car_passenger" depart="47.26" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car64" type="car_passenger" depart="48.01" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car65" type="car_passenger" depart="48.76" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="car66" type="car_passenger" depart="49.51" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car67" type="car_passenger" depart="50.26" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0"/>
    </vehicle>
    <vehicle id="car68" type="car_passenger" depart="51.01" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="car69" type="car_passenger" depart="51.76" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="car70" type="car_passenger" depart="52.51" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car71" type="car_passenger" depart="53.26" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car72" type="car_passenger" depart="54.01" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="car73" type="car_passenger" depart="54.76" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car74" type="car_passenger" depart="55.51" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="car75" type="car_passenger" depart="56.26" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car76" type="car_passenger" depart="57.01" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="car77" type="car_passenger" depart="57.76" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="car78" type="car_passenger" depart="58.51" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car79" type="car_passenger" depart="59.26" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car80" type="car_passenger" depart="60.02" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="car81" type="car_passenger" depart="60.77" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="car82" type="car_passenger" depart="61.52" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="car83" type="car_passenger" depart="62.27" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1"/>
    </vehicle>
    <vehicle id="car84" type="car_passenger" depart="63.02" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car85" type="car_passenger" depart="63.77" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car86" type="car_passenger" depart="64.52" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car87" type="car_passenger" depart="65.27" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="car88" type="car_passenger" depart="66.02" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="car89" type="car_passenger" depart="66.77" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car90" type="car_passenger" depart="67.52" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1"/>
    </vehicle>
    <vehicle id="car91" type="car_passenger" depart="68.27" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car92" type="car_passenger" depart="69.02" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car93" type="car_passenger" depart="69.77" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car94" type="car_passenger" depart="70.52" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car95" type="car_passenger" depart="71.27" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="car96" type="car_passenger" depart="72.02" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car97" type="car_passenger" depart="72.77" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="car98" type="car_passenger" depart="73.52" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car99" type="car_passenger" depart="74.27" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="car100" type="car_passenger" depart="75.02" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car101" type="car_passenger" depart="75.77" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="car102" type="car_passenger" depart="76.52" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car103" type="car_passenger" depart="77.27" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car104" type="car_passenger" depart="78.02" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="car105" type="car_passenger" depart="78.77" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car106" type="car_passenger" depart="79.52" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car107" type="car_passenger" depart="80.27" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car108" type="car_passenger" depart="81.02" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car109" type="car_passenger" depart="81.77" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0"/>
    </vehicle>
    <vehicle id="car110" type="car_passenger" depart="82.52" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="car111" type="car_passenger" depart="83.27" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car112" type="car_passenger" depart="84.02" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car113" type="car_passenger" depart="84.77" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="car114" type="car_passenger" depart="85.52" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="car115" type="car_passenger" depart="86.27" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="car116" type="car_passenger" depart="87.02" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="car117" type="car_passenger" depart="87.77" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car118" type="car_passenger" depart="88.52" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car119" type="car_passenger" depart="89.27" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1"/>
    </vehicle>
    <vehicle id="car120" type="car_passenger" depart="90.02" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="car121" type="car_passenger" depart="90.77" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car122" type="car_passenger" depart="91.52" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="car123" type="car_passenger" depart="92.27" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car124" type="car_passenger" depart="93.02" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="car125" type="car_passenger" depart="93.77" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2"/>
    </vehicle>
    <vehicle id="car126" type="car_passenger" depart="94.52" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="car127" type="car_passenger" depart="95.27" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car128" type="car_passenger" depart="96.02" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car129" type="car_passenger" depart="96.77" departLane="best" departSpeed="max">
        <route edges="B1B2"/>
    </vehicle>
    <vehicle id="car130" type="car_passenger" depart="97.52" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="car131" type="car_passenger" depart="98.27" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="car132" type="car_passenger" depart="99.02" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car133" type="car_passenger" depart="99.77" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="car134" type="car_passenger" depart="100.53" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car135" type="car_passenger" depart="101.28" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car136" type="car_passenger" depart="102.03" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="car137" type="car_passenger" depart="102.78" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="car138" type="car_passenger" depart="103.53" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car139" type="car_passenger" depart="104.28" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car140" type="car_passenger" depart="105.03" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car141" type="car_passenger" depart="105.78" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0"/>
    </vehicle>
    <vehicle id="car142" type="car_passenger" depart="106.53" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="car143" type="car_passenger" depart="107.28" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car144" type="car_passenger" depart="108.03" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car145" type="car_passenger" depart="108.78" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car146" type="car_passenger" depart="109.53" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car147" type="car_passenger" depart="110.28" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car148" type="car_passenger" depart="111.03" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="car149" type="car_passenger" depart="111.78" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="car150" type="car_passenger" depart="112.53" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car151" type="car_passenger" depart="113.28" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car152" type="car_passenger" depart="114.03" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car153" type="car_passenger" depart="114.78" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car154" type="car_passenger" depart="115.53" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="car155" type="car_passenger" depart="116.28" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="car156" type="car_passenger" depart="117.03" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="car157" type="car_passenger" depart="117.78" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car158" type="car_passenger" depart="118.53" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car159" type="car_passenger" depart="119.28" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1"/>
    </vehicle>
    <vehicle id="car160" type="car_passenger" depart="120.03" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car161" type="car_passenger" depart="120.78" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="car162" type="car_passenger" depart="121.53" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="car163" type="car_passenger" depart="122.28" departLane="best" departSpeed="max">
        <route edges="C1D1"/>
    </vehicle>
    <vehicle id="car164" type="car_passenger" depart="123.03" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="car165" type="car_passenger" depart="123.78" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car166" type="car_passenger" depart="124.53" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car167" type="car_passenger" depart="125.28" departLane="best" departSpeed="max">
        <route edges="B2A2"/>
    </vehicle>
    <vehicle id="car168" type="car_passenger" depart="126.03" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car169" type="car_passenger" depart="126.78" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car170" type="car_passenger" depart="127.53" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car171" type="car_passenger" depart="128.28" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car172" type="car_passenger" depart="129.03" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car173" type="car_passenger" depart="129.78" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car174" type="car_passenger" depart="130.53" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="car175" type="car_passenger" depart="131.28" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="car176" type="car_passenger" depart="132.03" departLane="best" departSpeed="max">
        <route edges="B1C1"/>
    </vehicle>
    <vehicle id="car177" type="car_passenger" depart="132.78" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car178" type="car_passenger" depart="133.53" departLane="best" departSpeed="max">
        <route edges="A1B1"/>
    </vehicle>
    <vehicle id="car179" type="car_passenger" depart="134.28" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car180" type="car_passenger" depart="135.03" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="car181" type="car_passenger" depart="135.78" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car182" type="car_passenger" depart="136.53" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2"/>
    </vehicle>
    <vehicle id="car183" type="car_passenger" depart="137.28" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="car184" type="car_passenger" depart="138.03" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car185" type="car_passenger" depart="138.78" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="car186" type="car_passenger" depart="139.53" departLane="best" departSpeed="max">
        <route edges="C2C1"/>
    </vehicle>
    <vehicle id="car187" type="car_passenger" depart="140.29" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car188" type="car_passenger" depart="141.04" departLane="best" departSpeed="max">
        <route edges="D0C0"/>
    </vehicle>
    <vehicle id="car189" type="car_passenger" depart="141.79" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car190" type="car_passenger" depart="142.54" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car191" type="car_passenger" depart="143.29" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car192" type="car_passenger" depart="144.04" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="car193" type="car_passenger" depart="144.79" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car194" type="car_passenger" depart="145.54" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="car195" type="car_passenger" depart="146.29" departLane="best" departSpeed="max">
        <route edges="A0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car196" type="car_passenger" depart="147.04" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car197" type="car_passenger" depart="147.79" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2"/>
    </vehicle>
    <vehicle id="car198" type="car_passenger" depart="148.54" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="car199" type="car_passenger" depart="149.29" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="car200" type="car_passenger" depart="150.04" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car201" type="car_passenger" depart="150.79" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="car202" type="car_passenger" depart="151.54" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="car203" type="car_passenger" depart="152.29" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car204" type="car_passenger" depart="153.04" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="car205" type="car_passenger" depart="153.79" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1"/>
    </vehicle>
    <vehicle id="car206" type="car_passenger" depart="154.54" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car207" type="car_passenger" depart="155.29" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1"/>
    </vehicle>
    <vehicle id="car208" type="car_passenger" depart="156.04" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car209" type="car_passenger" depart="156.79" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="car210" type="car_passenger" depart="157.54" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="car211" type="car_passenger" depart="158.29" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car212" type="car_passenger" depart="159.04" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D0"/>
    </vehicle>
    <vehicle id="car213" type="car_passenger" depart="159.79" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car214" type="car_passenger" depart="160.54" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car215" type="car_passenger" depart="161.29" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car216" type="car_passenger" depart="162.04" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car217" type="car_passenger" depart="162.79" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="car218" type="car_passenger" depart="163.54" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="car219" type="car_passenger" depart="164.29" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car220" type="car_passenger" depart="165.04" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="car221" type="car_passenger" depart="165.79" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car222" type="car_passenger" depart="166.54" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="car223" type="car_passenger" depart="167.29" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="car224" type="car_passenger" depart="168.04" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="car225" type="car_passenger" depart="168.79" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="car226" type="car_passenger" depart="169.54" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car227" type="car_passenger" depart="170.29" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car228" type="car_passenger" depart="171.04" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car229" type="car_passenger" depart="171.79" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car230" type="car_passenger" depart="172.54" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car231" type="car_passenger" depart="173.29" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car232" type="car_passenger" depart="174.04" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car233" type="car_passenger" depart="174.79" departLane="best" departSpeed="max">
        <route edges="C2B2"/>
    </vehicle>
    <vehicle id="car234" type="car_passenger" depart="175.54" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car235" type="car_passenger" depart="176.29" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car236" type="car_passenger" depart="177.04" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="car237" type="car_passenger" depart="177.79" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="car238" type="car_passenger" depart="178.54" departLane="best" departSpeed="max">
        <route edges="A0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car239" type="car_passenger" depart="179.29" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car240" type="car_passenger" depart="180.05" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car241" type="car_passenger" depart="180.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="car242" type="car_passenger" depart="181.55" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car243" type="car_passenger" depart="182.30" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car244" type="car_passenger" depart="183.05" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="car245" type="car_passenger" depart="183.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="car246" type="car_passenger" depart="184.55" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car247" type="car_passenger" depart="185.30" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car248" type="car_passenger" depart="186.05" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="car249" type="car_passenger" depart="186.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car250" type="car_passenger" depart="187.55" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car251" type="car_passenger" depart="188.30" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car252" type="car_passenger" depart="189.05" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="car253" type="car_passenger" depart="189.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car254" type="car_passenger" depart="190.55" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="car255" type="car_passenger" depart="191.30" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D0"/>
    </vehicle>
    <vehicle id="car256" type="car_passenger" depart="192.05" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="car257" type="car_passenger" depart="192.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car258" type="car_passenger" depart="193.55" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2"/>
    </vehicle>
    <vehicle id="car259" type="car_passenger" depart="194.30" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car260" type="car_passenger" depart="195.05" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car261" type="car_passenger" depart="195.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car262" type="car_passenger" depart="196.55" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="car263" type="car_passenger" depart="197.30" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="car264" type="car_passenger" depart="198.05" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="car265" type="car_passenger" depart="198.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car266" type="car_passenger" depart="199.55" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="car267" type="car_passenger" depart="200.30" departLane="best" departSpeed="max">
        <route edges="D0D1"/>
    </vehicle>
    <vehicle id="car268" type="car_passenger" depart="201.05" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car269" type="car_passenger" depart="201.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car270" type="car_passenger" depart="202.55" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="car271" type="car_passenger" depart="203.30" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="car272" type="car_passenger" depart="204.05" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car273" type="car_passenger" depart="204.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="car274" type="car_passenger" depart="205.55" departLane="best" departSpeed="max">
        <route edges="C2B2"/>
    </vehicle>
    <vehicle id="car275" type="car_passenger" depart="206.30" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="car276" type="car_passenger" depart="207.05" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car277" type="car_passenger" depart="207.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="car278" type="car_passenger" depart="208.55" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="car279" type="car_passenger" depart="209.30" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car280" type="car_passenger" depart="210.05" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="car281" type="car_passenger" depart="210.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="car282" type="car_passenger" depart="211.55" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car283" type="car_passenger" depart="212.30" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="car284" type="car_passenger" depart="213.05" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car285" type="car_passenger" depart="213.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="car286" type="car_passenger" depart="214.55" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car287" type="car_passenger" depart="215.30" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car288" type="car_passenger" depart="216.05" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car289" type="car_passenger" depart="216.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="car290" type="car_passenger" depart="217.55" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2"/>
    </vehicle>
    <vehicle id="car291" type="car_passenger" depart="218.30" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="car292" type="car_passenger" depart="219.05" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="car293" type="car_passenger" depart="219.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="car294" type="car_passenger" depart="220.56" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="car295" type="car_passenger" depart="221.31" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="car296" type="car_passenger" depart="222.06" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car297" type="car_passenger" depart="222.81" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="car298" type="car_passenger" depart="223.56" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="car299" type="car_passenger" depart="224.31" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="car300" type="car_passenger" depart="225.06" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="car301" type="car_passenger" depart="225.81" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car302" type="car_passenger" depart="226.56" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car303" type="car_passenger" depart="227.31" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="car304" type="car_passenger" depart="228.06" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="car305" type="car_passenger" depart="228.81" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="car306" type="car_passenger" depart="229.56" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="car307" type="car_passenger" depart="230.31" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="car308" type="car_passenger" depart="231.06" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car309" type="car_passenger" depart="231.81" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="car310" type="car_passenger" depart="232.56" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car311" type="car_passenger" depart="233.31" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="car312" type="car_passenger" depart="234.06" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car313" type="car_passenger" depart="234.81" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car314" type="car_passenger" depart="235.56" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="car315" type="car_passenger" depart="236.31" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car316" type="car_passenger" depart="237.06" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0"/>
    </vehicle>
    <vehicle id="car317" type="car_passenger" depart="237.81" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="car318" type="car_passenger" depart="238.56" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0D0"/>
    </vehicle>
    <vehicle id="car319" type="car_passenger" depart="239.31" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="car320" type="car_passenger" depart="240.06" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car321" type="car_passenger" depart="240.81" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1"/>
    </vehicle>
    <vehicle id="car322" type="car_passenger" depart="241.56" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="car323" type="car_passenger" depart="242.31" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car324" type="car_passenger" depart="243.06" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car325" type="car_passenger" depart="243.81" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="car326" type="car_passenger" depart="244.56" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="car327" type="car_passenger" depart="245.31" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car328" type="car_passenger" depart="246.06" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car329" type="car_passenger" depart="246.81" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car330" type="car_passenger" depart="247.56" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car331" type="car_passenger" depart="248.31" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="car332" type="car_passenger" depart="249.06" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="car333" type="car_passenger" depart="249.81" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car334" type="car_passenger" depart="250.56" departLane="best" departSpeed="max">
        <route edges="C0B0"/>
    </vehicle>
    <vehicle id="car335" type="car_passenger" depart="251.31" departLane="best" departSpeed="max">
        <route edges="D1C1"/>
    </vehicle>
    <vehicle id="car336" type="car_passenger" depart="252.06" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="car337" type="car_passenger" depart="252.81" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car338" type="car_passenger" depart="253.56" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="car339" type="car_passenger" depart="254.31" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car340" type="car_passenger" depart="255.06" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2"/>
    </vehicle>
    <vehicle id="car341" type="car_passenger" depart="255.81" departLane="best" departSpeed="max">
        <route edges="A0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car342" type="car_passenger" depart="256.56" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car343" type="car_passenger" depart="257.31" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="car344" type="car_passenger" depart="258.06" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="car345" type="car_passenger" depart="258.81" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="car346" type="car_passenger" depart="259.56" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="car347" type="car_passenger" depart="260.32" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car348" type="car_passenger" depart="261.07" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="car349" type="car_passenger" depart="261.82" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car350" type="car_passenger" depart="262.57" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="car351" type="car_passenger" depart="263.32" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="car352" type="car_passenger" depart="264.07" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="car353" type="car_passenger" depart="264.82" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="car354" type="car_passenger" depart="265.57" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0"/>
    </vehicle>
    <vehicle id="car355" type="car_passenger" depart="266.32" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car356" type="car_passenger" depart="267.07" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="car357" type="car_passenger" depart="267.82" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="car358" type="car_passenger" depart="268.57" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="car359" type="car_passenger" depart="269.32" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="car360" type="car_passenger" depart="270.07" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car361" type="car_passenger" depart="270.82" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car362" type="car_passenger" depart="271.57" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="car363" type="car_passenger" depart="272.32" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="car364" type="car_passenger" depart="273.07" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B0"/>
    </vehicle>
    <vehicle id="car365" type="car_passenger" depart="273.82" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="car366" type="car_passenger" depart="274.57" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car367" type="car_passenger" depart="275.32" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car368" type="car_passenger" depart="276.07" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="car369" type="car_passenger" depart="276.82" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car370" type="car_passenger" depart="277.57" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="car371" type="car_passenger" depart="278.32" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="car372" type="car_passenger" depart="279.07" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="car373" type="car_passenger" depart="279.82" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0D0"/>
    </vehicle>
    <vehicle id="car374" type="car_passenger" depart="280.57" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="car375" type="car_passenger" depart="281.32" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="car376" type="car_passenger" depart="282.07" departLane="best" departSpeed="max">
        <route edges="A1A0"/>
    </vehicle>
    <vehicle id="car377" type="car_passenger" depart="282.82" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car378" type="car_passenger" depart="283.57" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="car379" type="car_passenger" depart="284.32" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="car380" type="car_passenger" depart="285.07" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car381" type="car_passenger" depart="285.82" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="car382" type="car_passenger" depart="286.57" departLane="best" departSpeed="max">
        <route edges="C2B2"/>
    </vehicle>
    <vehicle id="car383" type="car_passenger" depart="287.32" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2D1 D1D2"/>
    </vehicle>
    <vehicle id="car384" type="car_passenger" depart="288.07" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="car385" type="car_passenger" depart="288.82" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="car386" type="car_passenger" depart="289.57" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car387" type="car_passenger" depart="290.32" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="car388" type="car_passenger" depart="291.07" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car389" type="car_passenger" depart="291.82" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1"/>
    </vehicle>
    <vehicle id="car390" type="car_passenger" depart="292.57" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="car391" type="car_passenger" depart="293.32" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="car392" type="car_passenger" depart="294.07" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="car393" type="car_passenger" depart="294.82" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="car394" type="car_passenger" depart="295.57" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="car395" type="car_passenger" depart="296.32" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car396" type="car_passenger" depart="297.07" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="car397" type="car_passenger" depart="297.82" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="car398" type="car_passenger" depart="298.57" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car399" type="car_passenger" depart="299.32" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="car400" type="car_passenger" depart="300.08" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="car401" type="car_passenger" depart="300.83" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="car402" type="car_passenger" depart="301.58" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="car403" type="car_passenger" depart="302.33" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car404" type="car_passenger" depart="303.08" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="car405" type="car_passenger" depart="303.83" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="car406" type="car_passenger" depart="304.58" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="car407" type="car_passenger" depart="305.33" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car408" type="car_passenger" depart="306.08" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="car409" type="car_passenger" depart="306.83" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="car410" type="car_passenger" depart="307.58" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="car411" type="car_passenger" depart="308.33" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="car412" type="car_passenger" depart="309.08" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car413" type="car_passenger" depart="309.83" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="car414" type="car_passenger" depart="310.58" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="car415" type="car_passenger" depart="311.33" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="car416" type="car_passenger" depart="312.08" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="car417" type="car_passenger" depart="312.83" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="car418" type="car_passenger" depart="313.58" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="car419" type="car_passenger" depart="314.33" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="car420" type="car_passenger" depart="315.08" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="car421" type="car_passenger" depart="315.83" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="car422" type="car_passenger" depart="316.58" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="car423" type="car_passenger" depart="317.33" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="car424" type="car_passenger" depart="318.08" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="car425" type="car_passenger" depart="318.83" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="car426" type="car_passenger" depart="319.58" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
</routes>
