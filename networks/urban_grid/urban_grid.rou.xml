<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 19:58:14.224148 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="urban_grid.net.xml"/>
    <additional-files value="urban_grid.vtypes.xml"/>
    <output-trip-file value="urban_grid.trips.xml"/>
    <route-file value="urban_grid.rou.xml"/>
    <trip-attributes value="type=&quot;car&quot; departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <fringe-factor value="10"/>
    <min-distance value="300.0"/>
    <period value="1.2"/>
</configuration>
-->

<!-- generated on 2026-12-14T19:58:14.064509+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="urban_grid.net.xml"/>
        <additional-files value="urban_grid.vtypes.xml"/>
        <route-files value="urban_grid.trips.xml"/>
    </input>

    <output>
        <output-file value="urban_grid.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" minGap="2.50" maxSpeed="13.89" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" accel="2.6" decel="4.5" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.20" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4B4"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="5" type="car" depart="6.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="6" type="car" depart="7.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="7" type="car" depart="8.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="8" type="car" depart="9.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="9" type="car" depart="10.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="10" type="car" depart="12.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="11" type="car" depart="13.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="12" type="car" depart="14.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="13" type="car" depart="15.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="14" type="car" depart="16.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="15" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="16" type="car" depart="19.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="17" type="car" depart="20.40" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="18" type="car" depart="21.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="19" type="car" depart="22.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="20" type="car" depart="24.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="21" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="22" type="car" depart="26.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="23" type="car" depart="27.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="24" type="car" depart="28.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="25" type="car" depart="30.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="26" type="car" depart="31.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="27" type="car" depart="32.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="28" type="car" depart="33.60" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="29" type="car" depart="34.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="30" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="31" type="car" depart="37.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="32" type="car" depart="38.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="33" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="34" type="car" depart="40.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="35" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="36" type="car" depart="43.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="37" type="car" depart="44.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="38" type="car" depart="45.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="39" type="car" depart="46.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="40" type="car" depart="48.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="41" type="car" depart="49.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="42" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="43" type="car" depart="51.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="44" type="car" depart="52.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="45" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="46" type="car" depart="55.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="47" type="car" depart="56.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="48" type="car" depart="57.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="49" type="car" depart="58.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="50" type="car" depart="60.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="51" type="car" depart="61.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="52" type="car" depart="62.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="53" type="car" depart="63.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="54" type="car" depart="64.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="55" type="car" depart="66.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="56" type="car" depart="67.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="57" type="car" depart="68.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="58" type="car" depart="69.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="59" type="car" depart="70.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    </vehicle>
    <vehicle id="60" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="61" type="car" depart="73.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="62" type="car" depart="74.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="63" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="64" type="car" depart="76.80" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="65" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="66" type="car" depart="79.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="67" type="car" depart="80.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="68" type="car" depart="81.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="69" type="car" depart="82.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="70" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="71" type="car" depart="85.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="72" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="73" type="car" depart="87.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="74" type="car" depart="88.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="75" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="76" type="car" depart="91.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="77" type="car" depart="92.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="78" type="car" depart="93.60" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="79" type="car" depart="94.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="80" type="car" depart="96.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="81" type="car" depart="97.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="82" type="car" depart="98.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="83" type="car" depart="99.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="84" type="car" depart="100.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="85" type="car" depart="102.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="86" type="car" depart="103.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="87" type="car" depart="104.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="88" type="car" depart="105.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="89" type="car" depart="106.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="90" type="car" depart="108.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="91" type="car" depart="109.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="92" type="car" depart="110.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="93" type="car" depart="111.60" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="94" type="car" depart="112.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="95" type="car" depart="114.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="96" type="car" depart="115.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="97" type="car" depart="116.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="98" type="car" depart="117.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="99" type="car" depart="118.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="100" type="car" depart="120.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="101" type="car" depart="121.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="102" type="car" depart="122.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="103" type="car" depart="123.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="104" type="car" depart="124.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="105" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="106" type="car" depart="127.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="107" type="car" depart="128.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="108" type="car" depart="129.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="109" type="car" depart="130.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="110" type="car" depart="132.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="111" type="car" depart="133.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="112" type="car" depart="134.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="113" type="car" depart="135.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="114" type="car" depart="136.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="115" type="car" depart="138.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="116" type="car" depart="139.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="117" type="car" depart="140.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="118" type="car" depart="141.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="119" type="car" depart="142.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="120" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="121" type="car" depart="145.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="122" type="car" depart="146.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="123" type="car" depart="147.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="124" type="car" depart="148.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="125" type="car" depart="150.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="126" type="car" depart="151.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="127" type="car" depart="152.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="128" type="car" depart="153.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="129" type="car" depart="154.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="130" type="car" depart="156.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="131" type="car" depart="157.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="132" type="car" depart="158.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="133" type="car" depart="159.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="134" type="car" depart="160.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="135" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="136" type="car" depart="163.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="137" type="car" depart="164.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="138" type="car" depart="165.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="139" type="car" depart="166.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="140" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="141" type="car" depart="169.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="142" type="car" depart="170.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="143" type="car" depart="171.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="144" type="car" depart="172.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="145" type="car" depart="174.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="146" type="car" depart="175.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="147" type="car" depart="176.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="148" type="car" depart="177.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="149" type="car" depart="178.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="150" type="car" depart="180.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="151" type="car" depart="181.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="152" type="car" depart="182.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="153" type="car" depart="183.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="154" type="car" depart="184.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="155" type="car" depart="186.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="156" type="car" depart="187.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="157" type="car" depart="188.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="158" type="car" depart="189.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="159" type="car" depart="190.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="160" type="car" depart="192.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="161" type="car" depart="193.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="162" type="car" depart="194.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="163" type="car" depart="195.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="164" type="car" depart="196.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="165" type="car" depart="198.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="166" type="car" depart="199.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="167" type="car" depart="200.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="168" type="car" depart="201.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="169" type="car" depart="202.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="170" type="car" depart="204.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="171" type="car" depart="205.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="172" type="car" depart="206.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="173" type="car" depart="207.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="174" type="car" depart="208.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="175" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="176" type="car" depart="211.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="177" type="car" depart="212.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="178" type="car" depart="213.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="179" type="car" depart="214.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="180" type="car" depart="216.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="181" type="car" depart="217.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="182" type="car" depart="218.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="183" type="car" depart="219.60" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="184" type="car" depart="220.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="185" type="car" depart="222.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="186" type="car" depart="223.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="187" type="car" depart="224.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="188" type="car" depart="225.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="189" type="car" depart="226.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="190" type="car" depart="228.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="191" type="car" depart="229.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="192" type="car" depart="230.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="193" type="car" depart="231.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="194" type="car" depart="232.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="195" type="car" depart="234.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="196" type="car" depart="235.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="197" type="car" depart="236.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="198" type="car" depart="237.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="199" type="car" depart="238.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="200" type="car" depart="240.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="201" type="car" depart="241.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="202" type="car" depart="242.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="203" type="car" depart="243.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="204" type="car" depart="244.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="205" type="car" depart="246.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="206" type="car" depart="247.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="207" type="car" depart="248.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="208" type="car" depart="249.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="209" type="car" depart="250.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="210" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="211" type="car" depart="253.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="212" type="car" depart="254.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="213" type="car" depart="255.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="214" type="car" depart="256.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="215" type="car" depart="258.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="216" type="car" depart="259.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="217" type="car" depart="260.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="218" type="car" depart="261.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="219" type="car" depart="262.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="220" type="car" depart="264.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="221" type="car" depart="265.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="222" type="car" depart="266.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="223" type="car" depart="267.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="224" type="car" depart="268.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="225" type="car" depart="270.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="226" type="car" depart="271.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="227" type="car" depart="272.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="228" type="car" depart="273.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="229" type="car" depart="274.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="230" type="car" depart="276.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="231" type="car" depart="277.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="232" type="car" depart="278.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="233" type="car" depart="279.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="234" type="car" depart="280.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="235" type="car" depart="282.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="236" type="car" depart="283.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="237" type="car" depart="284.40" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="238" type="car" depart="285.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="239" type="car" depart="286.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="240" type="car" depart="288.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="241" type="car" depart="289.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="242" type="car" depart="290.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="243" type="car" depart="291.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="244" type="car" depart="292.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="245" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="246" type="car" depart="295.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="247" type="car" depart="296.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="248" type="car" depart="297.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="249" type="car" depart="298.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="250" type="car" depart="300.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="251" type="car" depart="301.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="252" type="car" depart="302.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="253" type="car" depart="303.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="254" type="car" depart="304.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="255" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="256" type="car" depart="307.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="257" type="car" depart="308.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="258" type="car" depart="309.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="259" type="car" depart="310.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="260" type="car" depart="312.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="261" type="car" depart="313.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="262" type="car" depart="314.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="263" type="car" depart="315.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="264" type="car" depart="316.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="265" type="car" depart="318.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="266" type="car" depart="319.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="267" type="car" depart="320.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="268" type="car" depart="321.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="269" type="car" depart="322.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="270" type="car" depart="324.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="271" type="car" depart="325.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="272" type="car" depart="326.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="273" type="car" depart="327.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="274" type="car" depart="328.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="275" type="car" depart="330.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="276" type="car" depart="331.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="277" type="car" depart="332.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="278" type="car" depart="333.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="279" type="car" depart="334.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="280" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="281" type="car" depart="337.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="282" type="car" depart="338.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="283" type="car" depart="339.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="284" type="car" depart="340.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="285" type="car" depart="342.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="286" type="car" depart="343.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="287" type="car" depart="344.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="288" type="car" depart="345.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="289" type="car" depart="346.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="290" type="car" depart="348.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="291" type="car" depart="349.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="292" type="car" depart="350.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="293" type="car" depart="351.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="294" type="car" depart="352.80" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="295" type="car" depart="354.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="296" type="car" depart="355.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="297" type="car" depart="356.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="298" type="car" depart="357.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="299" type="car" depart="358.80" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="300" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="301" type="car" depart="361.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="302" type="car" depart="362.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1"/>
    </vehicle>
    <vehicle id="303" type="car" depart="363.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="304" type="car" depart="364.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="305" type="car" depart="366.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="306" type="car" depart="367.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="307" type="car" depart="368.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="308" type="car" depart="369.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="309" type="car" depart="370.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="310" type="car" depart="372.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="311" type="car" depart="373.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="312" type="car" depart="374.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="313" type="car" depart="375.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="314" type="car" depart="376.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="315" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="316" type="car" depart="379.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="317" type="car" depart="380.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="318" type="car" depart="381.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="319" type="car" depart="382.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="320" type="car" depart="384.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="321" type="car" depart="385.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="322" type="car" depart="386.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="323" type="car" depart="387.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="324" type="car" depart="388.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="325" type="car" depart="390.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="326" type="car" depart="391.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="327" type="car" depart="392.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="328" type="car" depart="393.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="329" type="car" depart="394.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="330" type="car" depart="396.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="331" type="car" depart="397.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="332" type="car" depart="398.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="333" type="car" depart="399.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="334" type="car" depart="400.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="335" type="car" depart="402.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="336" type="car" depart="403.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="337" type="car" depart="404.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="338" type="car" depart="405.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="339" type="car" depart="406.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="340" type="car" depart="408.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="341" type="car" depart="409.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="342" type="car" depart="410.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="343" type="car" depart="411.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="344" type="car" depart="412.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="345" type="car" depart="414.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="346" type="car" depart="415.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="347" type="car" depart="416.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="348" type="car" depart="417.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="349" type="car" depart="418.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="350" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="351" type="car" depart="421.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="352" type="car" depart="422.40" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="353" type="car" depart="423.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="354" type="car" depart="424.80" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="355" type="car" depart="426.00" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="356" type="car" depart="427.20" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="357" type="car" depart="428.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="358" type="car" depart="429.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="359" type="car" depart="430.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="360" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="361" type="car" depart="433.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="362" type="car" depart="434.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="363" type="car" depart="435.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="364" type="car" depart="436.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="365" type="car" depart="438.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="366" type="car" depart="439.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="367" type="car" depart="440.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="368" type="car" depart="441.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="369" type="car" depart="442.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="370" type="car" depart="444.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="371" type="car" depart="445.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="372" type="car" depart="446.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="373" type="car" depart="447.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="374" type="car" depart="448.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="375" type="car" depart="450.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="376" type="car" depart="451.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="377" type="car" depart="452.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="378" type="car" depart="453.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="379" type="car" depart="454.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="380" type="car" depart="456.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="381" type="car" depart="457.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="382" type="car" depart="458.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="383" type="car" depart="459.60" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="384" type="car" depart="460.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="385" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="386" type="car" depart="463.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="387" type="car" depart="464.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="388" type="car" depart="465.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="389" type="car" depart="466.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="390" type="car" depart="468.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="391" type="car" depart="469.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="392" type="car" depart="470.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="393" type="car" depart="471.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="394" type="car" depart="472.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="395" type="car" depart="474.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="396" type="car" depart="475.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="397" type="car" depart="476.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="398" type="car" depart="477.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="399" type="car" depart="478.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="400" type="car" depart="480.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="401" type="car" depart="481.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="402" type="car" depart="482.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="403" type="car" depart="483.60" departLane="best" departSpeed="max">
        <route edges="D2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="404" type="car" depart="484.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="405" type="car" depart="486.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="406" type="car" depart="487.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="407" type="car" depart="488.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="408" type="car" depart="489.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="409" type="car" depart="490.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="410" type="car" depart="492.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="411" type="car" depart="493.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="412" type="car" depart="494.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="413" type="car" depart="495.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="414" type="car" depart="496.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="415" type="car" depart="498.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="416" type="car" depart="499.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="417" type="car" depart="500.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="418" type="car" depart="501.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="419" type="car" depart="502.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="420" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="421" type="car" depart="505.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="422" type="car" depart="506.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="423" type="car" depart="507.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="424" type="car" depart="508.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="425" type="car" depart="510.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="426" type="car" depart="511.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="427" type="car" depart="512.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="428" type="car" depart="513.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="429" type="car" depart="514.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="430" type="car" depart="516.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="431" type="car" depart="517.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="432" type="car" depart="518.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="433" type="car" depart="519.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="434" type="car" depart="520.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="435" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="436" type="car" depart="523.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="437" type="car" depart="524.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="438" type="car" depart="525.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="439" type="car" depart="526.80" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="440" type="car" depart="528.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="441" type="car" depart="529.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="442" type="car" depart="530.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="443" type="car" depart="531.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="444" type="car" depart="532.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="445" type="car" depart="534.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="446" type="car" depart="535.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="447" type="car" depart="536.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="448" type="car" depart="537.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="449" type="car" depart="538.80" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="450" type="car" depart="540.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="451" type="car" depart="541.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="452" type="car" depart="542.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="453" type="car" depart="543.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="454" type="car" depart="544.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="455" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="456" type="car" depart="547.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="457" type="car" depart="548.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="458" type="car" depart="549.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="459" type="car" depart="550.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="460" type="car" depart="552.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="461" type="car" depart="553.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="462" type="car" depart="554.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="463" type="car" depart="555.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="464" type="car" depart="556.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4C3"/>
    </vehicle>
    <vehicle id="465" type="car" depart="558.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="466" type="car" depart="559.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="467" type="car" depart="560.40" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="468" type="car" depart="561.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="469" type="car" depart="562.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="470" type="car" depart="564.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="471" type="car" depart="565.20" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="472" type="car" depart="566.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="473" type="car" depart="567.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="474" type="car" depart="568.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="475" type="car" depart="570.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="476" type="car" depart="571.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="477" type="car" depart="572.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="478" type="car" depart="573.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="479" type="car" depart="574.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="480" type="car" depart="576.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="481" type="car" depart="577.20" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="482" type="car" depart="578.40" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="483" type="car" depart="579.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="484" type="car" depart="580.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="485" type="car" depart="582.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="486" type="car" depart="583.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="487" type="car" depart="584.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="488" type="car" depart="585.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="489" type="car" depart="586.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="490" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="491" type="car" depart="589.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="492" type="car" depart="590.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="493" type="car" depart="591.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="494" type="car" depart="592.80" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="495" type="car" depart="594.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="496" type="car" depart="595.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="497" type="car" depart="596.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="498" type="car" depart="597.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="499" type="car" depart="598.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="500" type="car" depart="600.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="501" type="car" depart="601.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="502" type="car" depart="602.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="503" type="car" depart="603.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="504" type="car" depart="604.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="505" type="car" depart="606.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="506" type="car" depart="607.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="507" type="car" depart="608.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="508" type="car" depart="609.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="509" type="car" depart="610.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="510" type="car" depart="612.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="511" type="car" depart="613.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="512" type="car" depart="614.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="513" type="car" depart="615.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="514" type="car" depart="616.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="515" type="car" depart="618.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="516" type="car" depart="619.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="517" type="car" depart="620.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="518" type="car" depart="621.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="519" type="car" depart="622.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="520" type="car" depart="624.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D2"/>
    </vehicle>
    <vehicle id="521" type="car" depart="625.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="522" type="car" depart="626.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="523" type="car" depart="627.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="524" type="car" depart="628.80" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="525" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="526" type="car" depart="631.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="527" type="car" depart="632.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="528" type="car" depart="633.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="529" type="car" depart="634.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="530" type="car" depart="636.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="531" type="car" depart="637.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="532" type="car" depart="638.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="533" type="car" depart="639.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="534" type="car" depart="640.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="535" type="car" depart="642.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="536" type="car" depart="643.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="537" type="car" depart="644.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="538" type="car" depart="645.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="539" type="car" depart="646.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="540" type="car" depart="648.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="541" type="car" depart="649.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="542" type="car" depart="650.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="543" type="car" depart="651.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="544" type="car" depart="652.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="545" type="car" depart="654.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="546" type="car" depart="655.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="547" type="car" depart="656.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="548" type="car" depart="657.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="549" type="car" depart="658.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="550" type="car" depart="660.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="551" type="car" depart="661.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="552" type="car" depart="662.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="553" type="car" depart="663.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="554" type="car" depart="664.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="555" type="car" depart="666.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="556" type="car" depart="667.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="557" type="car" depart="668.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="558" type="car" depart="669.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="559" type="car" depart="670.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="560" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="561" type="car" depart="673.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="562" type="car" depart="674.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="563" type="car" depart="675.60" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="564" type="car" depart="676.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="565" type="car" depart="678.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="566" type="car" depart="679.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="567" type="car" depart="680.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="568" type="car" depart="681.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="569" type="car" depart="682.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="570" type="car" depart="684.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="571" type="car" depart="685.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="572" type="car" depart="686.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="573" type="car" depart="687.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="574" type="car" depart="688.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="575" type="car" depart="690.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="576" type="car" depart="691.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="577" type="car" depart="692.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="578" type="car" depart="693.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="579" type="car" depart="694.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="580" type="car" depart="696.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="581" type="car" depart="697.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="582" type="car" depart="698.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="583" type="car" depart="699.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="584" type="car" depart="700.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="585" type="car" depart="702.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="586" type="car" depart="703.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="587" type="car" depart="704.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="588" type="car" depart="705.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="589" type="car" depart="706.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="590" type="car" depart="708.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="591" type="car" depart="709.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="592" type="car" depart="710.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="593" type="car" depart="711.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="594" type="car" depart="712.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="595" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="596" type="car" depart="715.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="597" type="car" depart="716.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="598" type="car" depart="717.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="599" type="car" depart="718.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="600" type="car" depart="720.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="601" type="car" depart="721.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="602" type="car" depart="722.40" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3right3"/>
    </vehicle>
    <vehicle id="603" type="car" depart="723.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="604" type="car" depart="724.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="605" type="car" depart="726.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="606" type="car" depart="727.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="607" type="car" depart="728.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="608" type="car" depart="729.60" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="609" type="car" depart="730.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="610" type="car" depart="732.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="611" type="car" depart="733.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="612" type="car" depart="734.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="613" type="car" depart="735.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="614" type="car" depart="736.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="615" type="car" depart="738.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="616" type="car" depart="739.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="617" type="car" depart="740.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="618" type="car" depart="741.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="619" type="car" depart="742.80" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="620" type="car" depart="744.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="621" type="car" depart="745.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="622" type="car" depart="746.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="623" type="car" depart="747.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="624" type="car" depart="748.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="625" type="car" depart="750.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="626" type="car" depart="751.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="627" type="car" depart="752.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="628" type="car" depart="753.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="629" type="car" depart="754.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="630" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="631" type="car" depart="757.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="632" type="car" depart="758.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="633" type="car" depart="759.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="634" type="car" depart="760.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="635" type="car" depart="762.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="636" type="car" depart="763.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="637" type="car" depart="764.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="638" type="car" depart="765.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="639" type="car" depart="766.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="640" type="car" depart="768.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="641" type="car" depart="769.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="642" type="car" depart="770.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="643" type="car" depart="771.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="644" type="car" depart="772.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="645" type="car" depart="774.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="646" type="car" depart="775.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="647" type="car" depart="776.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="648" type="car" depart="777.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="649" type="car" depart="778.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="650" type="car" depart="780.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="651" type="car" depart="781.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="652" type="car" depart="782.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="653" type="car" depart="783.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="654" type="car" depart="784.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="655" type="car" depart="786.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="656" type="car" depart="787.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="657" type="car" depart="788.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="658" type="car" depart="789.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="659" type="car" depart="790.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="660" type="car" depart="792.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="661" type="car" depart="793.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="662" type="car" depart="794.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="663" type="car" depart="795.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="664" type="car" depart="796.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="665" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="666" type="car" depart="799.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="667" type="car" depart="800.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="668" type="car" depart="801.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="669" type="car" depart="802.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="670" type="car" depart="804.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="671" type="car" depart="805.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="672" type="car" depart="806.40" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="673" type="car" depart="807.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="674" type="car" depart="808.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="675" type="car" depart="810.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="676" type="car" depart="811.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="677" type="car" depart="812.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="678" type="car" depart="813.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="679" type="car" depart="814.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="680" type="car" depart="816.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="681" type="car" depart="817.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="682" type="car" depart="818.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="683" type="car" depart="819.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="684" type="car" depart="820.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="685" type="car" depart="822.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="686" type="car" depart="823.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="687" type="car" depart="824.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="688" type="car" depart="825.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="689" type="car" depart="826.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="690" type="car" depart="828.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="691" type="car" depart="829.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="692" type="car" depart="830.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="693" type="car" depart="831.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="694" type="car" depart="832.80" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="695" type="car" depart="834.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="696" type="car" depart="835.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="697" type="car" depart="836.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="698" type="car" depart="837.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="699" type="car" depart="838.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="700" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="701" type="car" depart="841.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="702" type="car" depart="842.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="703" type="car" depart="843.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="704" type="car" depart="844.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="705" type="car" depart="846.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="706" type="car" depart="847.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="707" type="car" depart="848.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="708" type="car" depart="849.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="709" type="car" depart="850.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="710" type="car" depart="852.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="711" type="car" depart="853.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="712" type="car" depart="854.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="713" type="car" depart="855.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="714" type="car" depart="856.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="715" type="car" depart="858.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="716" type="car" depart="859.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="717" type="car" depart="860.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="718" type="car" depart="861.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="719" type="car" depart="862.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="720" type="car" depart="864.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="721" type="car" depart="865.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="722" type="car" depart="866.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="723" type="car" depart="867.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="724" type="car" depart="868.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="725" type="car" depart="870.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="726" type="car" depart="871.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="727" type="car" depart="872.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="728" type="car" depart="873.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="729" type="car" depart="874.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="730" type="car" depart="876.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="731" type="car" depart="877.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="732" type="car" depart="878.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="733" type="car" depart="879.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="734" type="car" depart="880.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="735" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="736" type="car" depart="883.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="737" type="car" depart="884.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="738" type="car" depart="885.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="739" type="car" depart="886.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="740" type="car" depart="888.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="741" type="car" depart="889.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="742" type="car" depart="890.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="743" type="car" depart="891.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="744" type="car" depart="892.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="745" type="car" depart="894.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="746" type="car" depart="895.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="747" type="car" depart="896.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="748" type="car" depart="897.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="749" type="car" depart="898.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="750" type="car" depart="900.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="751" type="car" depart="901.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="752" type="car" depart="902.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="753" type="car" depart="903.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="754" type="car" depart="904.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="755" type="car" depart="906.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="756" type="car" depart="907.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="757" type="car" depart="908.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="758" type="car" depart="909.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="759" type="car" depart="910.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="760" type="car" depart="912.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="761" type="car" depart="913.20" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="762" type="car" depart="914.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="763" type="car" depart="915.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="764" type="car" depart="916.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="765" type="car" depart="918.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="766" type="car" depart="919.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="767" type="car" depart="920.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="768" type="car" depart="921.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="769" type="car" depart="922.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="770" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="771" type="car" depart="925.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="772" type="car" depart="926.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="773" type="car" depart="927.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="774" type="car" depart="928.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="775" type="car" depart="930.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="776" type="car" depart="931.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="777" type="car" depart="932.40" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="778" type="car" depart="933.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4C4"/>
    </vehicle>
    <vehicle id="779" type="car" depart="934.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="780" type="car" depart="936.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="781" type="car" depart="937.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="782" type="car" depart="938.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="783" type="car" depart="939.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="784" type="car" depart="940.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="785" type="car" depart="942.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="786" type="car" depart="943.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="787" type="car" depart="944.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="788" type="car" depart="945.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="789" type="car" depart="946.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="790" type="car" depart="948.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="791" type="car" depart="949.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="792" type="car" depart="950.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="793" type="car" depart="951.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="794" type="car" depart="952.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="795" type="car" depart="954.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="796" type="car" depart="955.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="797" type="car" depart="956.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="798" type="car" depart="957.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="799" type="car" depart="958.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="800" type="car" depart="960.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="801" type="car" depart="961.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="802" type="car" depart="962.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="803" type="car" depart="963.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="804" type="car" depart="964.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="805" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="806" type="car" depart="967.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="807" type="car" depart="968.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="808" type="car" depart="969.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="809" type="car" depart="970.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="810" type="car" depart="972.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="811" type="car" depart="973.20" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="812" type="car" depart="974.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="813" type="car" depart="975.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="814" type="car" depart="976.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="815" type="car" depart="978.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="816" type="car" depart="979.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="817" type="car" depart="980.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="818" type="car" depart="981.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="819" type="car" depart="982.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="820" type="car" depart="984.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4top3"/>
    </vehicle>
    <vehicle id="821" type="car" depart="985.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="822" type="car" depart="986.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="823" type="car" depart="987.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="824" type="car" depart="988.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="825" type="car" depart="990.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="826" type="car" depart="991.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="827" type="car" depart="992.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="828" type="car" depart="993.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="829" type="car" depart="994.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="830" type="car" depart="996.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="831" type="car" depart="997.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="832" type="car" depart="998.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="833" type="car" depart="999.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="834" type="car" depart="1000.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="835" type="car" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="836" type="car" depart="1003.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="837" type="car" depart="1004.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="838" type="car" depart="1005.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="839" type="car" depart="1006.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="840" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="841" type="car" depart="1009.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="842" type="car" depart="1010.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="843" type="car" depart="1011.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="844" type="car" depart="1012.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="845" type="car" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="846" type="car" depart="1015.20" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="847" type="car" depart="1016.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="848" type="car" depart="1017.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="849" type="car" depart="1018.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="850" type="car" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="851" type="car" depart="1021.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="852" type="car" depart="1022.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="853" type="car" depart="1023.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="854" type="car" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="855" type="car" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="856" type="car" depart="1027.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="857" type="car" depart="1028.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="858" type="car" depart="1029.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="859" type="car" depart="1030.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="860" type="car" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="861" type="car" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="862" type="car" depart="1034.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="863" type="car" depart="1035.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="864" type="car" depart="1036.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="865" type="car" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="866" type="car" depart="1039.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="867" type="car" depart="1040.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="868" type="car" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="869" type="car" depart="1042.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="870" type="car" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="871" type="car" depart="1045.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="872" type="car" depart="1046.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="873" type="car" depart="1047.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="874" type="car" depart="1048.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="875" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="876" type="car" depart="1051.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="877" type="car" depart="1052.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="878" type="car" depart="1053.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="879" type="car" depart="1054.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="880" type="car" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="881" type="car" depart="1057.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="882" type="car" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="883" type="car" depart="1059.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="884" type="car" depart="1060.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="885" type="car" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="886" type="car" depart="1063.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="887" type="car" depart="1064.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="888" type="car" depart="1065.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="889" type="car" depart="1066.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="890" type="car" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="891" type="car" depart="1069.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="892" type="car" depart="1070.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="893" type="car" depart="1071.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="894" type="car" depart="1072.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="895" type="car" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="896" type="car" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="897" type="car" depart="1076.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="898" type="car" depart="1077.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="899" type="car" depart="1078.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="900" type="car" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="901" type="car" depart="1081.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="902" type="car" depart="1082.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="903" type="car" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="904" type="car" depart="1084.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="905" type="car" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="906" type="car" depart="1087.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1D1"/>
    </vehicle>
    <vehicle id="907" type="car" depart="1088.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="908" type="car" depart="1089.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="909" type="car" depart="1090.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="910" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="911" type="car" depart="1093.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="912" type="car" depart="1094.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="913" type="car" depart="1095.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="914" type="car" depart="1096.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="915" type="car" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="916" type="car" depart="1099.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="917" type="car" depart="1100.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="918" type="car" depart="1101.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="919" type="car" depart="1102.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="920" type="car" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="921" type="car" depart="1105.20" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="922" type="car" depart="1106.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="923" type="car" depart="1107.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="924" type="car" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="925" type="car" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="926" type="car" depart="1111.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="927" type="car" depart="1112.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="928" type="car" depart="1113.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="929" type="car" depart="1114.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="930" type="car" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="931" type="car" depart="1117.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="932" type="car" depart="1118.40" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="933" type="car" depart="1119.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="934" type="car" depart="1120.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="935" type="car" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="936" type="car" depart="1123.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="937" type="car" depart="1124.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="938" type="car" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3right3"/>
    </vehicle>
    <vehicle id="939" type="car" depart="1126.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="940" type="car" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="941" type="car" depart="1129.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="942" type="car" depart="1130.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="943" type="car" depart="1131.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="944" type="car" depart="1132.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="945" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="946" type="car" depart="1135.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="947" type="car" depart="1136.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="948" type="car" depart="1137.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="949" type="car" depart="1138.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="950" type="car" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="951" type="car" depart="1141.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="952" type="car" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="953" type="car" depart="1143.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="954" type="car" depart="1144.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="955" type="car" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="956" type="car" depart="1147.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="957" type="car" depart="1148.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="958" type="car" depart="1149.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="959" type="car" depart="1150.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="960" type="car" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="961" type="car" depart="1153.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="962" type="car" depart="1154.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="963" type="car" depart="1155.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="964" type="car" depart="1156.80" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="965" type="car" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="966" type="car" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="967" type="car" depart="1160.40" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="968" type="car" depart="1161.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="969" type="car" depart="1162.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="970" type="car" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="971" type="car" depart="1165.20" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="972" type="car" depart="1166.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="973" type="car" depart="1167.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="974" type="car" depart="1168.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="975" type="car" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="976" type="car" depart="1171.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="977" type="car" depart="1172.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="978" type="car" depart="1173.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="979" type="car" depart="1174.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="980" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="981" type="car" depart="1177.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="982" type="car" depart="1178.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="983" type="car" depart="1179.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="984" type="car" depart="1180.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="985" type="car" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="986" type="car" depart="1183.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="987" type="car" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="988" type="car" depart="1185.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="989" type="car" depart="1186.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="990" type="car" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="991" type="car" depart="1189.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="992" type="car" depart="1190.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="993" type="car" depart="1191.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="994" type="car" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="995" type="car" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="996" type="car" depart="1195.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="997" type="car" depart="1196.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="998" type="car" depart="1197.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="999" type="car" depart="1198.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1000" type="car" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="1001" type="car" depart="1201.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="1002" type="car" depart="1202.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1003" type="car" depart="1203.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4B4"/>
    </vehicle>
    <vehicle id="1004" type="car" depart="1204.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1005" type="car" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1006" type="car" depart="1207.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1007" type="car" depart="1208.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1008" type="car" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="1009" type="car" depart="1210.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1010" type="car" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1011" type="car" depart="1213.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="1012" type="car" depart="1214.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1013" type="car" depart="1215.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1014" type="car" depart="1216.80" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1015" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1016" type="car" depart="1219.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="1017" type="car" depart="1220.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1018" type="car" depart="1221.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="1019" type="car" depart="1222.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1020" type="car" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1021" type="car" depart="1225.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1022" type="car" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1023" type="car" depart="1227.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1024" type="car" depart="1228.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1025" type="car" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1026" type="car" depart="1231.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1027" type="car" depart="1232.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1028" type="car" depart="1233.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1029" type="car" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1030" type="car" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1031" type="car" depart="1237.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1032" type="car" depart="1238.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1033" type="car" depart="1239.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1034" type="car" depart="1240.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1035" type="car" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1036" type="car" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1037" type="car" depart="1244.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1038" type="car" depart="1245.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1039" type="car" depart="1246.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="1040" type="car" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1041" type="car" depart="1249.20" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1042" type="car" depart="1250.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1043" type="car" depart="1251.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1044" type="car" depart="1252.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1045" type="car" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1046" type="car" depart="1255.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1047" type="car" depart="1256.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="1048" type="car" depart="1257.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1049" type="car" depart="1258.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="1050" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1051" type="car" depart="1261.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1052" type="car" depart="1262.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1053" type="car" depart="1263.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1054" type="car" depart="1264.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="1055" type="car" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1056" type="car" depart="1267.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1057" type="car" depart="1268.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="1058" type="car" depart="1269.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1059" type="car" depart="1270.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1060" type="car" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1061" type="car" depart="1273.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1062" type="car" depart="1274.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1063" type="car" depart="1275.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1064" type="car" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1065" type="car" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1066" type="car" depart="1279.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1067" type="car" depart="1280.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1068" type="car" depart="1281.60" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1069" type="car" depart="1282.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1070" type="car" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1071" type="car" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1072" type="car" depart="1286.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1073" type="car" depart="1287.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1074" type="car" depart="1288.80" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="1075" type="car" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1076" type="car" depart="1291.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1077" type="car" depart="1292.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1078" type="car" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1079" type="car" depart="1294.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1080" type="car" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1081" type="car" depart="1297.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="1082" type="car" depart="1298.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1083" type="car" depart="1299.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="1084" type="car" depart="1300.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="1085" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="1086" type="car" depart="1303.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1087" type="car" depart="1304.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1088" type="car" depart="1305.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1089" type="car" depart="1306.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1090" type="car" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="1091" type="car" depart="1309.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1092" type="car" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1093" type="car" depart="1311.60" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1094" type="car" depart="1312.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1095" type="car" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1096" type="car" depart="1315.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="1097" type="car" depart="1316.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1098" type="car" depart="1317.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1099" type="car" depart="1318.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1100" type="car" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1101" type="car" depart="1321.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1102" type="car" depart="1322.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1103" type="car" depart="1323.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1104" type="car" depart="1324.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1105" type="car" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1106" type="car" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1107" type="car" depart="1328.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1108" type="car" depart="1329.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1109" type="car" depart="1330.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1110" type="car" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="1111" type="car" depart="1333.20" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="1112" type="car" depart="1334.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="1113" type="car" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1D1"/>
    </vehicle>
    <vehicle id="1114" type="car" depart="1336.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1115" type="car" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="1116" type="car" depart="1339.20" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1117" type="car" depart="1340.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1118" type="car" depart="1341.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1119" type="car" depart="1342.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4top3"/>
    </vehicle>
    <vehicle id="1120" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1121" type="car" depart="1345.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="1122" type="car" depart="1346.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1123" type="car" depart="1347.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1124" type="car" depart="1348.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1125" type="car" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1126" type="car" depart="1351.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1127" type="car" depart="1352.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1128" type="car" depart="1353.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1129" type="car" depart="1354.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1130" type="car" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1131" type="car" depart="1357.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1132" type="car" depart="1358.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="1133" type="car" depart="1359.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1134" type="car" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1135" type="car" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1136" type="car" depart="1363.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1137" type="car" depart="1364.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="1138" type="car" depart="1365.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1139" type="car" depart="1366.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1140" type="car" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1141" type="car" depart="1369.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1142" type="car" depart="1370.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1143" type="car" depart="1371.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="1144" type="car" depart="1372.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1145" type="car" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1146" type="car" depart="1375.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1147" type="car" depart="1376.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="1148" type="car" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1149" type="car" depart="1378.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1150" type="car" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1151" type="car" depart="1381.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1152" type="car" depart="1382.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1153" type="car" depart="1383.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="1154" type="car" depart="1384.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1155" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1156" type="car" depart="1387.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1157" type="car" depart="1388.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1158" type="car" depart="1389.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1159" type="car" depart="1390.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1160" type="car" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="1161" type="car" depart="1393.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1162" type="car" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1163" type="car" depart="1395.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1164" type="car" depart="1396.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1165" type="car" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="1166" type="car" depart="1399.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1167" type="car" depart="1400.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1168" type="car" depart="1401.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1169" type="car" depart="1402.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1170" type="car" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1171" type="car" depart="1405.20" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1172" type="car" depart="1406.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1173" type="car" depart="1407.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1174" type="car" depart="1408.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1175" type="car" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1176" type="car" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1177" type="car" depart="1412.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="1178" type="car" depart="1413.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1179" type="car" depart="1414.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="1180" type="car" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1181" type="car" depart="1417.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1182" type="car" depart="1418.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1183" type="car" depart="1419.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1184" type="car" depart="1420.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1185" type="car" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="1186" type="car" depart="1423.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="1187" type="car" depart="1424.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1188" type="car" depart="1425.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1189" type="car" depart="1426.80" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1190" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1191" type="car" depart="1429.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="1192" type="car" depart="1430.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1193" type="car" depart="1431.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1194" type="car" depart="1432.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1195" type="car" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1196" type="car" depart="1435.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1197" type="car" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1198" type="car" depart="1437.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1199" type="car" depart="1438.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1200" type="car" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1201" type="car" depart="1441.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1202" type="car" depart="1442.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1203" type="car" depart="1443.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1204" type="car" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1205" type="car" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1206" type="car" depart="1447.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="1207" type="car" depart="1448.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1208" type="car" depart="1449.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1209" type="car" depart="1450.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1210" type="car" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1211" type="car" depart="1453.20" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1212" type="car" depart="1454.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1213" type="car" depart="1455.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="1214" type="car" depart="1456.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1215" type="car" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="1216" type="car" depart="1459.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="1217" type="car" depart="1460.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1218" type="car" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1219" type="car" depart="1462.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1220" type="car" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1221" type="car" depart="1465.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1222" type="car" depart="1466.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="1223" type="car" depart="1467.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1224" type="car" depart="1468.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1225" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1226" type="car" depart="1471.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1227" type="car" depart="1472.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1228" type="car" depart="1473.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="1229" type="car" depart="1474.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="1230" type="car" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="1231" type="car" depart="1477.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1232" type="car" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1233" type="car" depart="1479.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1234" type="car" depart="1480.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1235" type="car" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1236" type="car" depart="1483.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1237" type="car" depart="1484.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="1238" type="car" depart="1485.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1239" type="car" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0C0"/>
    </vehicle>
    <vehicle id="1240" type="car" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1241" type="car" depart="1489.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1242" type="car" depart="1490.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="1243" type="car" depart="1491.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1244" type="car" depart="1492.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1245" type="car" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1246" type="car" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1247" type="car" depart="1496.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1248" type="car" depart="1497.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1249" type="car" depart="1498.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1250" type="car" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1251" type="car" depart="1501.20" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="1252" type="car" depart="1502.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1253" type="car" depart="1503.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4E3"/>
    </vehicle>
    <vehicle id="1254" type="car" depart="1504.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1255" type="car" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1256" type="car" depart="1507.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1257" type="car" depart="1508.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1258" type="car" depart="1509.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1259" type="car" depart="1510.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1260" type="car" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1261" type="car" depart="1513.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1262" type="car" depart="1514.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1263" type="car" depart="1515.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1264" type="car" depart="1516.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1265" type="car" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1266" type="car" depart="1519.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1267" type="car" depart="1520.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1268" type="car" depart="1521.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1269" type="car" depart="1522.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1270" type="car" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4A3"/>
    </vehicle>
    <vehicle id="1271" type="car" depart="1525.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1272" type="car" depart="1526.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1273" type="car" depart="1527.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1274" type="car" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1275" type="car" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1276" type="car" depart="1531.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="1277" type="car" depart="1532.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1278" type="car" depart="1533.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="1279" type="car" depart="1534.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1280" type="car" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1281" type="car" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="1282" type="car" depart="1538.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1283" type="car" depart="1539.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1284" type="car" depart="1540.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1285" type="car" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1286" type="car" depart="1543.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1287" type="car" depart="1544.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1288" type="car" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1289" type="car" depart="1546.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1290" type="car" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1291" type="car" depart="1549.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1292" type="car" depart="1550.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1293" type="car" depart="1551.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1294" type="car" depart="1552.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1295" type="car" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1296" type="car" depart="1555.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1297" type="car" depart="1556.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1298" type="car" depart="1557.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="1299" type="car" depart="1558.80" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="1300" type="car" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1301" type="car" depart="1561.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1302" type="car" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="1303" type="car" depart="1563.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1304" type="car" depart="1564.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1305" type="car" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="1306" type="car" depart="1567.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="1307" type="car" depart="1568.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="1308" type="car" depart="1569.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4D3"/>
    </vehicle>
    <vehicle id="1309" type="car" depart="1570.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1310" type="car" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="1311" type="car" depart="1573.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1312" type="car" depart="1574.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="1313" type="car" depart="1575.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1314" type="car" depart="1576.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1315" type="car" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1316" type="car" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1317" type="car" depart="1580.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1318" type="car" depart="1581.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1319" type="car" depart="1582.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1320" type="car" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1321" type="car" depart="1585.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1322" type="car" depart="1586.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1323" type="car" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1324" type="car" depart="1588.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1325" type="car" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1326" type="car" depart="1591.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1327" type="car" depart="1592.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1328" type="car" depart="1593.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1329" type="car" depart="1594.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1330" type="car" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1331" type="car" depart="1597.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1332" type="car" depart="1598.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1333" type="car" depart="1599.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1334" type="car" depart="1600.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1335" type="car" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1336" type="car" depart="1603.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1337" type="car" depart="1604.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1338" type="car" depart="1605.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1339" type="car" depart="1606.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="1340" type="car" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1341" type="car" depart="1609.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1342" type="car" depart="1610.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1343" type="car" depart="1611.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="1344" type="car" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1345" type="car" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1346" type="car" depart="1615.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1347" type="car" depart="1616.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1348" type="car" depart="1617.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1349" type="car" depart="1618.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1350" type="car" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="1351" type="car" depart="1621.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1352" type="car" depart="1622.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1353" type="car" depart="1623.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="1354" type="car" depart="1624.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1355" type="car" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1356" type="car" depart="1627.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1357" type="car" depart="1628.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1358" type="car" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1359" type="car" depart="1630.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1360" type="car" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1361" type="car" depart="1633.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1362" type="car" depart="1634.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1363" type="car" depart="1635.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1364" type="car" depart="1636.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1365" type="car" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1366" type="car" depart="1639.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1367" type="car" depart="1640.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1368" type="car" depart="1641.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1369" type="car" depart="1642.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1370" type="car" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="1371" type="car" depart="1645.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1372" type="car" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1373" type="car" depart="1647.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1374" type="car" depart="1648.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1375" type="car" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1376" type="car" depart="1651.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1377" type="car" depart="1652.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="1378" type="car" depart="1653.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1379" type="car" depart="1654.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="1380" type="car" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="1381" type="car" depart="1657.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1382" type="car" depart="1658.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="1383" type="car" depart="1659.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1384" type="car" depart="1660.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1385" type="car" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="1386" type="car" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1387" type="car" depart="1664.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1388" type="car" depart="1665.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1389" type="car" depart="1666.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1390" type="car" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1391" type="car" depart="1669.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1392" type="car" depart="1670.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1393" type="car" depart="1671.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1394" type="car" depart="1672.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1395" type="car" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1396" type="car" depart="1675.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1397" type="car" depart="1676.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="1398" type="car" depart="1677.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1399" type="car" depart="1678.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1400" type="car" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="1401" type="car" depart="1681.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1402" type="car" depart="1682.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1403" type="car" depart="1683.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1404" type="car" depart="1684.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1405" type="car" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1406" type="car" depart="1687.20" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1407" type="car" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1408" type="car" depart="1689.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1409" type="car" depart="1690.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1410" type="car" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="1411" type="car" depart="1693.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1412" type="car" depart="1694.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="1413" type="car" depart="1695.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1414" type="car" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1415" type="car" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1416" type="car" depart="1699.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1417" type="car" depart="1700.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1418" type="car" depart="1701.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1419" type="car" depart="1702.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1420" type="car" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1421" type="car" depart="1705.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="1422" type="car" depart="1706.40" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1423" type="car" depart="1707.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1424" type="car" depart="1708.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="1425" type="car" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1426" type="car" depart="1711.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1427" type="car" depart="1712.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="1428" type="car" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1429" type="car" depart="1714.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1430" type="car" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="1431" type="car" depart="1717.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1432" type="car" depart="1718.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1433" type="car" depart="1719.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1434" type="car" depart="1720.80" departLane="best" departSpeed="max">
        <route edges="D3D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="1435" type="car" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1right1"/>
    </vehicle>
    <vehicle id="1436" type="car" depart="1723.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1437" type="car" depart="1724.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="1438" type="car" depart="1725.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1439" type="car" depart="1726.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1440" type="car" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1441" type="car" depart="1729.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1442" type="car" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1443" type="car" depart="1731.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1444" type="car" depart="1732.80" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="1445" type="car" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1446" type="car" depart="1735.20" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1447" type="car" depart="1736.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="1448" type="car" depart="1737.60" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1449" type="car" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1450" type="car" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1451" type="car" depart="1741.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1452" type="car" depart="1742.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1453" type="car" depart="1743.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1454" type="car" depart="1744.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1455" type="car" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1456" type="car" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1457" type="car" depart="1748.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1458" type="car" depart="1749.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1459" type="car" depart="1750.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1460" type="car" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1461" type="car" depart="1753.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1462" type="car" depart="1754.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1463" type="car" depart="1755.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1464" type="car" depart="1756.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1465" type="car" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1466" type="car" depart="1759.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1467" type="car" depart="1760.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1468" type="car" depart="1761.60" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1469" type="car" depart="1762.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1470" type="car" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1471" type="car" depart="1765.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1472" type="car" depart="1766.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="1473" type="car" depart="1767.60" departLane="best" departSpeed="max">
        <route edges="D0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1474" type="car" depart="1768.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1475" type="car" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1476" type="car" depart="1771.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1477" type="car" depart="1772.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1478" type="car" depart="1773.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="1479" type="car" depart="1774.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1480" type="car" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1481" type="car" depart="1777.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1482" type="car" depart="1778.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1483" type="car" depart="1779.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1484" type="car" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1485" type="car" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1486" type="car" depart="1783.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="1487" type="car" depart="1784.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1488" type="car" depart="1785.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="1489" type="car" depart="1786.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="1490" type="car" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1491" type="car" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1492" type="car" depart="1790.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1493" type="car" depart="1791.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1494" type="car" depart="1792.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1495" type="car" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1496" type="car" depart="1795.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1497" type="car" depart="1796.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1498" type="car" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="1499" type="car" depart="1798.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1500" type="car" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1501" type="car" depart="1801.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1502" type="car" depart="1802.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1503" type="car" depart="1803.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1504" type="car" depart="1804.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1505" type="car" depart="1806.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1506" type="car" depart="1807.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1507" type="car" depart="1808.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1508" type="car" depart="1809.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="1509" type="car" depart="1810.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1510" type="car" depart="1812.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1511" type="car" depart="1813.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1512" type="car" depart="1814.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="1513" type="car" depart="1815.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1514" type="car" depart="1816.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1515" type="car" depart="1818.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1516" type="car" depart="1819.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1517" type="car" depart="1820.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1518" type="car" depart="1821.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1519" type="car" depart="1822.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1520" type="car" depart="1824.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1521" type="car" depart="1825.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1522" type="car" depart="1826.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1523" type="car" depart="1827.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1524" type="car" depart="1828.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1525" type="car" depart="1830.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1526" type="car" depart="1831.20" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1527" type="car" depart="1832.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1528" type="car" depart="1833.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="1529" type="car" depart="1834.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1530" type="car" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1531" type="car" depart="1837.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1532" type="car" depart="1838.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1533" type="car" depart="1839.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1534" type="car" depart="1840.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1535" type="car" depart="1842.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="1536" type="car" depart="1843.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1537" type="car" depart="1844.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1538" type="car" depart="1845.60" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1539" type="car" depart="1846.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1540" type="car" depart="1848.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1541" type="car" depart="1849.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1542" type="car" depart="1850.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1543" type="car" depart="1851.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1544" type="car" depart="1852.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1545" type="car" depart="1854.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1546" type="car" depart="1855.20" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1547" type="car" depart="1856.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1548" type="car" depart="1857.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="1549" type="car" depart="1858.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1550" type="car" depart="1860.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1551" type="car" depart="1861.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1552" type="car" depart="1862.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="1553" type="car" depart="1863.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="1554" type="car" depart="1864.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1555" type="car" depart="1866.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1556" type="car" depart="1867.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1557" type="car" depart="1868.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1558" type="car" depart="1869.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1559" type="car" depart="1870.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1560" type="car" depart="1872.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1561" type="car" depart="1873.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1562" type="car" depart="1874.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1563" type="car" depart="1875.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1564" type="car" depart="1876.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="1565" type="car" depart="1878.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1566" type="car" depart="1879.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1567" type="car" depart="1880.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1568" type="car" depart="1881.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1569" type="car" depart="1882.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1570" type="car" depart="1884.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1571" type="car" depart="1885.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1572" type="car" depart="1886.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1573" type="car" depart="1887.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="1574" type="car" depart="1888.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1575" type="car" depart="1890.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="1576" type="car" depart="1891.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1577" type="car" depart="1892.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1578" type="car" depart="1893.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="1579" type="car" depart="1894.80" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1580" type="car" depart="1896.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1581" type="car" depart="1897.20" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1582" type="car" depart="1898.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1583" type="car" depart="1899.60" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1584" type="car" depart="1900.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1585" type="car" depart="1902.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1586" type="car" depart="1903.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1587" type="car" depart="1904.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1588" type="car" depart="1905.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1589" type="car" depart="1906.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1590" type="car" depart="1908.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1591" type="car" depart="1909.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1592" type="car" depart="1910.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="1593" type="car" depart="1911.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="1594" type="car" depart="1912.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="1595" type="car" depart="1914.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1596" type="car" depart="1915.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1597" type="car" depart="1916.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1598" type="car" depart="1917.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1599" type="car" depart="1918.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1600" type="car" depart="1920.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1601" type="car" depart="1921.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1602" type="car" depart="1922.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1603" type="car" depart="1923.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1604" type="car" depart="1924.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1605" type="car" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1606" type="car" depart="1927.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1607" type="car" depart="1928.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="1608" type="car" depart="1929.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1609" type="car" depart="1930.80" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1610" type="car" depart="1932.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="1611" type="car" depart="1933.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1612" type="car" depart="1934.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1613" type="car" depart="1935.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1614" type="car" depart="1936.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1615" type="car" depart="1938.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1616" type="car" depart="1939.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1617" type="car" depart="1940.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1618" type="car" depart="1941.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1619" type="car" depart="1942.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1620" type="car" depart="1944.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="1621" type="car" depart="1945.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="1622" type="car" depart="1946.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1623" type="car" depart="1947.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1624" type="car" depart="1948.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1625" type="car" depart="1950.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1626" type="car" depart="1951.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4E3"/>
    </vehicle>
    <vehicle id="1627" type="car" depart="1952.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1628" type="car" depart="1953.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1629" type="car" depart="1954.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1630" type="car" depart="1956.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1631" type="car" depart="1957.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1632" type="car" depart="1958.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1633" type="car" depart="1959.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1634" type="car" depart="1960.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1635" type="car" depart="1962.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1636" type="car" depart="1963.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1637" type="car" depart="1964.40" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1638" type="car" depart="1965.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1639" type="car" depart="1966.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1640" type="car" depart="1968.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0D0"/>
    </vehicle>
    <vehicle id="1641" type="car" depart="1969.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1642" type="car" depart="1970.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1643" type="car" depart="1971.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1644" type="car" depart="1972.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1645" type="car" depart="1974.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1646" type="car" depart="1975.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1647" type="car" depart="1976.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1648" type="car" depart="1977.60" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1649" type="car" depart="1978.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1650" type="car" depart="1980.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1651" type="car" depart="1981.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1652" type="car" depart="1982.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1653" type="car" depart="1983.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1654" type="car" depart="1984.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1655" type="car" depart="1986.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1656" type="car" depart="1987.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="1657" type="car" depart="1988.40" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1658" type="car" depart="1989.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1659" type="car" depart="1990.80" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1660" type="car" depart="1992.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1661" type="car" depart="1993.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="1662" type="car" depart="1994.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="1663" type="car" depart="1995.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1664" type="car" depart="1996.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1665" type="car" depart="1998.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="1666" type="car" depart="1999.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1667" type="car" depart="2000.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1668" type="car" depart="2001.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="1669" type="car" depart="2002.80" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1670" type="car" depart="2004.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="1671" type="car" depart="2005.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1672" type="car" depart="2006.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1673" type="car" depart="2007.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1674" type="car" depart="2008.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1675" type="car" depart="2010.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="1676" type="car" depart="2011.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1677" type="car" depart="2012.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1678" type="car" depart="2013.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1679" type="car" depart="2014.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1680" type="car" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1681" type="car" depart="2017.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1682" type="car" depart="2018.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1683" type="car" depart="2019.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1684" type="car" depart="2020.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="1685" type="car" depart="2022.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="1686" type="car" depart="2023.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1687" type="car" depart="2024.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="1688" type="car" depart="2025.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="1689" type="car" depart="2026.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1690" type="car" depart="2028.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1691" type="car" depart="2029.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1692" type="car" depart="2030.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1693" type="car" depart="2031.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="1694" type="car" depart="2032.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1695" type="car" depart="2034.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1696" type="car" depart="2035.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1697" type="car" depart="2036.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1698" type="car" depart="2037.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1699" type="car" depart="2038.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="1700" type="car" depart="2040.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1701" type="car" depart="2041.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1702" type="car" depart="2042.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="1703" type="car" depart="2043.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="1704" type="car" depart="2044.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1705" type="car" depart="2046.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="1706" type="car" depart="2047.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1707" type="car" depart="2048.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1708" type="car" depart="2049.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1709" type="car" depart="2050.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1710" type="car" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="1711" type="car" depart="2053.20" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1712" type="car" depart="2054.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="1713" type="car" depart="2055.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1714" type="car" depart="2056.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1715" type="car" depart="2058.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="1716" type="car" depart="2059.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1717" type="car" depart="2060.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1718" type="car" depart="2061.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1719" type="car" depart="2062.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1720" type="car" depart="2064.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="1721" type="car" depart="2065.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1722" type="car" depart="2066.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1723" type="car" depart="2067.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1724" type="car" depart="2068.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1725" type="car" depart="2070.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1726" type="car" depart="2071.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1727" type="car" depart="2072.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="1728" type="car" depart="2073.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="1729" type="car" depart="2074.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="1730" type="car" depart="2076.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="1731" type="car" depart="2077.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1732" type="car" depart="2078.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1733" type="car" depart="2079.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1734" type="car" depart="2080.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1735" type="car" depart="2082.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1736" type="car" depart="2083.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1737" type="car" depart="2084.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1738" type="car" depart="2085.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="1739" type="car" depart="2086.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1740" type="car" depart="2088.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1741" type="car" depart="2089.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1742" type="car" depart="2090.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1743" type="car" depart="2091.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1744" type="car" depart="2092.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1745" type="car" depart="2094.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1746" type="car" depart="2095.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1747" type="car" depart="2096.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1748" type="car" depart="2097.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1749" type="car" depart="2098.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="1750" type="car" depart="2100.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1751" type="car" depart="2101.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1752" type="car" depart="2102.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="1753" type="car" depart="2103.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1754" type="car" depart="2104.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1755" type="car" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1756" type="car" depart="2107.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1757" type="car" depart="2108.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="1758" type="car" depart="2109.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1759" type="car" depart="2110.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1760" type="car" depart="2112.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="1761" type="car" depart="2113.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1762" type="car" depart="2114.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1763" type="car" depart="2115.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1764" type="car" depart="2116.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1765" type="car" depart="2118.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1766" type="car" depart="2119.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1767" type="car" depart="2120.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1768" type="car" depart="2121.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1769" type="car" depart="2122.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1770" type="car" depart="2124.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1771" type="car" depart="2125.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1772" type="car" depart="2126.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1773" type="car" depart="2127.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1774" type="car" depart="2128.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1775" type="car" depart="2130.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1776" type="car" depart="2131.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1777" type="car" depart="2132.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="1778" type="car" depart="2133.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1779" type="car" depart="2134.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1780" type="car" depart="2136.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1781" type="car" depart="2137.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1782" type="car" depart="2138.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1783" type="car" depart="2139.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1784" type="car" depart="2140.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1785" type="car" depart="2142.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1786" type="car" depart="2143.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1787" type="car" depart="2144.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1788" type="car" depart="2145.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="1789" type="car" depart="2146.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="1790" type="car" depart="2148.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1791" type="car" depart="2149.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1792" type="car" depart="2150.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1793" type="car" depart="2151.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1794" type="car" depart="2152.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1795" type="car" depart="2154.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1796" type="car" depart="2155.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1797" type="car" depart="2156.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1798" type="car" depart="2157.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1799" type="car" depart="2158.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1800" type="car" depart="2160.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="1801" type="car" depart="2161.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1802" type="car" depart="2162.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1803" type="car" depart="2163.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="1804" type="car" depart="2164.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1805" type="car" depart="2166.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1806" type="car" depart="2167.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="1807" type="car" depart="2168.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1808" type="car" depart="2169.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1809" type="car" depart="2170.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="1810" type="car" depart="2172.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="1811" type="car" depart="2173.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1812" type="car" depart="2174.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="1813" type="car" depart="2175.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1814" type="car" depart="2176.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1815" type="car" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1816" type="car" depart="2179.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1817" type="car" depart="2180.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1818" type="car" depart="2181.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="1819" type="car" depart="2182.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1820" type="car" depart="2184.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1821" type="car" depart="2185.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="1822" type="car" depart="2186.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1823" type="car" depart="2187.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="1824" type="car" depart="2188.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1825" type="car" depart="2190.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1826" type="car" depart="2191.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1827" type="car" depart="2192.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1828" type="car" depart="2193.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1829" type="car" depart="2194.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1830" type="car" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1831" type="car" depart="2197.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1832" type="car" depart="2198.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1833" type="car" depart="2199.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="1834" type="car" depart="2200.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1835" type="car" depart="2202.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1836" type="car" depart="2203.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1837" type="car" depart="2204.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1838" type="car" depart="2205.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="1839" type="car" depart="2206.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1840" type="car" depart="2208.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1841" type="car" depart="2209.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1842" type="car" depart="2210.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1843" type="car" depart="2211.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1844" type="car" depart="2212.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1845" type="car" depart="2214.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1846" type="car" depart="2215.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1847" type="car" depart="2216.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="1848" type="car" depart="2217.60" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1849" type="car" depart="2218.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="1850" type="car" depart="2220.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1851" type="car" depart="2221.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1852" type="car" depart="2222.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1853" type="car" depart="2223.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1854" type="car" depart="2224.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1855" type="car" depart="2226.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="1856" type="car" depart="2227.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1857" type="car" depart="2228.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1858" type="car" depart="2229.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1859" type="car" depart="2230.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="1860" type="car" depart="2232.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1861" type="car" depart="2233.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1862" type="car" depart="2234.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1863" type="car" depart="2235.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1864" type="car" depart="2236.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1865" type="car" depart="2238.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1866" type="car" depart="2239.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1867" type="car" depart="2240.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1868" type="car" depart="2241.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1869" type="car" depart="2242.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="1870" type="car" depart="2244.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1871" type="car" depart="2245.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1872" type="car" depart="2246.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1873" type="car" depart="2247.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1874" type="car" depart="2248.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3C3"/>
    </vehicle>
    <vehicle id="1875" type="car" depart="2250.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="1876" type="car" depart="2251.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1877" type="car" depart="2252.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1878" type="car" depart="2253.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1879" type="car" depart="2254.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1880" type="car" depart="2256.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="1881" type="car" depart="2257.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1882" type="car" depart="2258.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1883" type="car" depart="2259.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1884" type="car" depart="2260.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1885" type="car" depart="2262.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1886" type="car" depart="2263.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1887" type="car" depart="2264.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1888" type="car" depart="2265.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="1889" type="car" depart="2266.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1890" type="car" depart="2268.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1891" type="car" depart="2269.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1892" type="car" depart="2270.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1893" type="car" depart="2271.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1894" type="car" depart="2272.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1895" type="car" depart="2274.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1896" type="car" depart="2275.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1897" type="car" depart="2276.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1898" type="car" depart="2277.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1899" type="car" depart="2278.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1900" type="car" depart="2280.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1901" type="car" depart="2281.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1902" type="car" depart="2282.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="1903" type="car" depart="2283.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1904" type="car" depart="2284.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1905" type="car" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1906" type="car" depart="2287.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="1907" type="car" depart="2288.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1908" type="car" depart="2289.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1909" type="car" depart="2290.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1910" type="car" depart="2292.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1911" type="car" depart="2293.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1912" type="car" depart="2294.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1913" type="car" depart="2295.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1914" type="car" depart="2296.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="1915" type="car" depart="2298.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="1916" type="car" depart="2299.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="1917" type="car" depart="2300.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1918" type="car" depart="2301.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="1919" type="car" depart="2302.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1920" type="car" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1921" type="car" depart="2305.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1922" type="car" depart="2306.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1923" type="car" depart="2307.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1924" type="car" depart="2308.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1925" type="car" depart="2310.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1926" type="car" depart="2311.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1927" type="car" depart="2312.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1928" type="car" depart="2313.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1929" type="car" depart="2314.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1930" type="car" depart="2316.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="1931" type="car" depart="2317.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1932" type="car" depart="2318.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="1933" type="car" depart="2319.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1934" type="car" depart="2320.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1935" type="car" depart="2322.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="1936" type="car" depart="2323.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1937" type="car" depart="2324.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1938" type="car" depart="2325.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1939" type="car" depart="2326.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="1940" type="car" depart="2328.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="1941" type="car" depart="2329.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1942" type="car" depart="2330.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1943" type="car" depart="2331.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1944" type="car" depart="2332.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="1945" type="car" depart="2334.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1946" type="car" depart="2335.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1947" type="car" depart="2336.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1948" type="car" depart="2337.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1949" type="car" depart="2338.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1950" type="car" depart="2340.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1951" type="car" depart="2341.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1952" type="car" depart="2342.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1953" type="car" depart="2343.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="1954" type="car" depart="2344.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1955" type="car" depart="2346.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1956" type="car" depart="2347.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="1957" type="car" depart="2348.40" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1958" type="car" depart="2349.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="1959" type="car" depart="2350.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1960" type="car" depart="2352.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1961" type="car" depart="2353.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1962" type="car" depart="2354.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1963" type="car" depart="2355.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1964" type="car" depart="2356.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="1965" type="car" depart="2358.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1966" type="car" depart="2359.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1967" type="car" depart="2360.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1968" type="car" depart="2361.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1969" type="car" depart="2362.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1970" type="car" depart="2364.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1971" type="car" depart="2365.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1972" type="car" depart="2366.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1973" type="car" depart="2367.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1974" type="car" depart="2368.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1975" type="car" depart="2370.00" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="1976" type="car" depart="2371.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="1977" type="car" depart="2372.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1978" type="car" depart="2373.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="1979" type="car" depart="2374.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="1980" type="car" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1981" type="car" depart="2377.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1982" type="car" depart="2378.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="1983" type="car" depart="2379.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="1984" type="car" depart="2380.80" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1985" type="car" depart="2382.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="1986" type="car" depart="2383.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="1987" type="car" depart="2384.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="1988" type="car" depart="2385.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="1989" type="car" depart="2386.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="1990" type="car" depart="2388.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="1991" type="car" depart="2389.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1992" type="car" depart="2390.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1993" type="car" depart="2391.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="1994" type="car" depart="2392.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1995" type="car" depart="2394.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1996" type="car" depart="2395.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1997" type="car" depart="2396.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1998" type="car" depart="2397.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="1999" type="car" depart="2398.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2000" type="car" depart="2400.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2001" type="car" depart="2401.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="2002" type="car" depart="2402.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2003" type="car" depart="2403.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="2004" type="car" depart="2404.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2005" type="car" depart="2406.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="2006" type="car" depart="2407.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2007" type="car" depart="2408.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2008" type="car" depart="2409.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="2009" type="car" depart="2410.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2010" type="car" depart="2412.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2011" type="car" depart="2413.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2012" type="car" depart="2414.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2013" type="car" depart="2415.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2014" type="car" depart="2416.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2015" type="car" depart="2418.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2016" type="car" depart="2419.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2017" type="car" depart="2420.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2018" type="car" depart="2421.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="2019" type="car" depart="2422.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="2020" type="car" depart="2424.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2021" type="car" depart="2425.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2022" type="car" depart="2426.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2023" type="car" depart="2427.60" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="2024" type="car" depart="2428.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2025" type="car" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="2026" type="car" depart="2431.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2027" type="car" depart="2432.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2028" type="car" depart="2433.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2029" type="car" depart="2434.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2030" type="car" depart="2436.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2031" type="car" depart="2437.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2032" type="car" depart="2438.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2033" type="car" depart="2439.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2034" type="car" depart="2440.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2035" type="car" depart="2442.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2036" type="car" depart="2443.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2037" type="car" depart="2444.40" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2038" type="car" depart="2445.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2039" type="car" depart="2446.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="2040" type="car" depart="2448.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2041" type="car" depart="2449.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2042" type="car" depart="2450.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="2043" type="car" depart="2451.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2044" type="car" depart="2452.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2045" type="car" depart="2454.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2046" type="car" depart="2455.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2047" type="car" depart="2456.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2048" type="car" depart="2457.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2049" type="car" depart="2458.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="2050" type="car" depart="2460.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2051" type="car" depart="2461.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2052" type="car" depart="2462.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2053" type="car" depart="2463.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2054" type="car" depart="2464.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2055" type="car" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2056" type="car" depart="2467.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2057" type="car" depart="2468.40" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2058" type="car" depart="2469.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2059" type="car" depart="2470.80" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2060" type="car" depart="2472.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="2061" type="car" depart="2473.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2062" type="car" depart="2474.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2063" type="car" depart="2475.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2064" type="car" depart="2476.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2065" type="car" depart="2478.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="2066" type="car" depart="2479.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2067" type="car" depart="2480.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2068" type="car" depart="2481.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2069" type="car" depart="2482.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2070" type="car" depart="2484.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2071" type="car" depart="2485.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="2072" type="car" depart="2486.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2073" type="car" depart="2487.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="2074" type="car" depart="2488.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2075" type="car" depart="2490.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2076" type="car" depart="2491.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2077" type="car" depart="2492.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2078" type="car" depart="2493.60" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2079" type="car" depart="2494.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2080" type="car" depart="2496.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2081" type="car" depart="2497.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2082" type="car" depart="2498.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2083" type="car" depart="2499.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2084" type="car" depart="2500.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2085" type="car" depart="2502.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2086" type="car" depart="2503.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="2087" type="car" depart="2504.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="2088" type="car" depart="2505.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2089" type="car" depart="2506.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2090" type="car" depart="2508.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="2091" type="car" depart="2509.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2092" type="car" depart="2510.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="2093" type="car" depart="2511.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2094" type="car" depart="2512.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2095" type="car" depart="2514.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2096" type="car" depart="2515.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2097" type="car" depart="2516.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2098" type="car" depart="2517.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2099" type="car" depart="2518.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="2100" type="car" depart="2520.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2101" type="car" depart="2521.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2102" type="car" depart="2522.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2103" type="car" depart="2523.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2104" type="car" depart="2524.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="2105" type="car" depart="2526.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2106" type="car" depart="2527.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2107" type="car" depart="2528.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="2108" type="car" depart="2529.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="2109" type="car" depart="2530.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="2110" type="car" depart="2532.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2111" type="car" depart="2533.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2112" type="car" depart="2534.40" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2113" type="car" depart="2535.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2114" type="car" depart="2536.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2115" type="car" depart="2538.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2116" type="car" depart="2539.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2117" type="car" depart="2540.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2118" type="car" depart="2541.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2119" type="car" depart="2542.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2120" type="car" depart="2544.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2121" type="car" depart="2545.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2122" type="car" depart="2546.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2123" type="car" depart="2547.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="2124" type="car" depart="2548.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="2125" type="car" depart="2550.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2126" type="car" depart="2551.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2127" type="car" depart="2552.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2128" type="car" depart="2553.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2129" type="car" depart="2554.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2130" type="car" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2131" type="car" depart="2557.20" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2132" type="car" depart="2558.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="2133" type="car" depart="2559.60" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2134" type="car" depart="2560.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2135" type="car" depart="2562.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2136" type="car" depart="2563.20" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2137" type="car" depart="2564.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2138" type="car" depart="2565.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2139" type="car" depart="2566.80" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="2140" type="car" depart="2568.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2141" type="car" depart="2569.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2142" type="car" depart="2570.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="2143" type="car" depart="2571.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="2144" type="car" depart="2572.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2145" type="car" depart="2574.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2146" type="car" depart="2575.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2147" type="car" depart="2576.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="2148" type="car" depart="2577.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2149" type="car" depart="2578.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2150" type="car" depart="2580.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="2151" type="car" depart="2581.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2152" type="car" depart="2582.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2153" type="car" depart="2583.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2154" type="car" depart="2584.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2155" type="car" depart="2586.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2156" type="car" depart="2587.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2157" type="car" depart="2588.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2158" type="car" depart="2589.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="2159" type="car" depart="2590.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2160" type="car" depart="2592.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="2161" type="car" depart="2593.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2162" type="car" depart="2594.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="2163" type="car" depart="2595.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="2164" type="car" depart="2596.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="2165" type="car" depart="2598.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2166" type="car" depart="2599.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2167" type="car" depart="2600.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2168" type="car" depart="2601.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2169" type="car" depart="2602.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2170" type="car" depart="2604.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2171" type="car" depart="2605.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2172" type="car" depart="2606.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2173" type="car" depart="2607.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2174" type="car" depart="2608.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="2175" type="car" depart="2610.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2176" type="car" depart="2611.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="2177" type="car" depart="2612.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2178" type="car" depart="2613.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2179" type="car" depart="2614.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2180" type="car" depart="2616.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2181" type="car" depart="2617.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="2182" type="car" depart="2618.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2183" type="car" depart="2619.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2184" type="car" depart="2620.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2185" type="car" depart="2622.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="2186" type="car" depart="2623.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2187" type="car" depart="2624.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="2188" type="car" depart="2625.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="2189" type="car" depart="2626.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2190" type="car" depart="2628.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2191" type="car" depart="2629.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2192" type="car" depart="2630.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2193" type="car" depart="2631.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2194" type="car" depart="2632.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2195" type="car" depart="2634.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="2196" type="car" depart="2635.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="2197" type="car" depart="2636.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2198" type="car" depart="2637.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2199" type="car" depart="2638.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2200" type="car" depart="2640.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2201" type="car" depart="2641.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2202" type="car" depart="2642.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2203" type="car" depart="2643.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="2204" type="car" depart="2644.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2205" type="car" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2206" type="car" depart="2647.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2207" type="car" depart="2648.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2208" type="car" depart="2649.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2209" type="car" depart="2650.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2210" type="car" depart="2652.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="2211" type="car" depart="2653.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2212" type="car" depart="2654.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2213" type="car" depart="2655.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="2214" type="car" depart="2656.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2215" type="car" depart="2658.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2216" type="car" depart="2659.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2217" type="car" depart="2660.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2218" type="car" depart="2661.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2219" type="car" depart="2662.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="2220" type="car" depart="2664.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2221" type="car" depart="2665.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2222" type="car" depart="2666.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2223" type="car" depart="2667.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2224" type="car" depart="2668.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2225" type="car" depart="2670.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2226" type="car" depart="2671.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2227" type="car" depart="2672.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2228" type="car" depart="2673.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="2229" type="car" depart="2674.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="2230" type="car" depart="2676.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2231" type="car" depart="2677.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2232" type="car" depart="2678.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2233" type="car" depart="2679.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2234" type="car" depart="2680.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="2235" type="car" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2236" type="car" depart="2683.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2237" type="car" depart="2684.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2238" type="car" depart="2685.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2239" type="car" depart="2686.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2240" type="car" depart="2688.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="2241" type="car" depart="2689.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="2242" type="car" depart="2690.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2243" type="car" depart="2691.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2244" type="car" depart="2692.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2245" type="car" depart="2694.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2246" type="car" depart="2695.20" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2247" type="car" depart="2696.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2248" type="car" depart="2697.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2249" type="car" depart="2698.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2250" type="car" depart="2700.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2251" type="car" depart="2701.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="2252" type="car" depart="2702.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2253" type="car" depart="2703.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="2254" type="car" depart="2704.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2255" type="car" depart="2706.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2256" type="car" depart="2707.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2257" type="car" depart="2708.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2258" type="car" depart="2709.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2259" type="car" depart="2710.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2260" type="car" depart="2712.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2261" type="car" depart="2713.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2262" type="car" depart="2714.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2263" type="car" depart="2715.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2264" type="car" depart="2716.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2265" type="car" depart="2718.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="2266" type="car" depart="2719.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="2267" type="car" depart="2720.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2268" type="car" depart="2721.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="2269" type="car" depart="2722.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2270" type="car" depart="2724.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="2271" type="car" depart="2725.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="2272" type="car" depart="2726.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2273" type="car" depart="2727.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2274" type="car" depart="2728.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2275" type="car" depart="2730.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2276" type="car" depart="2731.20" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2277" type="car" depart="2732.40" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2278" type="car" depart="2733.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2279" type="car" depart="2734.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2280" type="car" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="2281" type="car" depart="2737.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2282" type="car" depart="2738.40" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2283" type="car" depart="2739.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2284" type="car" depart="2740.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2285" type="car" depart="2742.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2286" type="car" depart="2743.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2287" type="car" depart="2744.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2288" type="car" depart="2745.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="2289" type="car" depart="2746.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2290" type="car" depart="2748.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2291" type="car" depart="2749.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2292" type="car" depart="2750.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2293" type="car" depart="2751.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2294" type="car" depart="2752.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2295" type="car" depart="2754.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2296" type="car" depart="2755.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2297" type="car" depart="2756.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2298" type="car" depart="2757.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2299" type="car" depart="2758.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2300" type="car" depart="2760.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2301" type="car" depart="2761.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2302" type="car" depart="2762.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2303" type="car" depart="2763.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2304" type="car" depart="2764.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="2305" type="car" depart="2766.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="2306" type="car" depart="2767.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="2307" type="car" depart="2768.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2308" type="car" depart="2769.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2309" type="car" depart="2770.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2310" type="car" depart="2772.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2311" type="car" depart="2773.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="2312" type="car" depart="2774.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2313" type="car" depart="2775.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="2314" type="car" depart="2776.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2315" type="car" depart="2778.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2316" type="car" depart="2779.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2317" type="car" depart="2780.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2318" type="car" depart="2781.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2319" type="car" depart="2782.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="2320" type="car" depart="2784.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2321" type="car" depart="2785.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2322" type="car" depart="2786.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="2323" type="car" depart="2787.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2324" type="car" depart="2788.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2325" type="car" depart="2790.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2326" type="car" depart="2791.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2327" type="car" depart="2792.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2328" type="car" depart="2793.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="2329" type="car" depart="2794.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2330" type="car" depart="2796.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2331" type="car" depart="2797.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="2332" type="car" depart="2798.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2333" type="car" depart="2799.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2334" type="car" depart="2800.80" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2335" type="car" depart="2802.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2336" type="car" depart="2803.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2337" type="car" depart="2804.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="2338" type="car" depart="2805.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2339" type="car" depart="2806.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="2340" type="car" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2341" type="car" depart="2809.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2342" type="car" depart="2810.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="2343" type="car" depart="2811.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2344" type="car" depart="2812.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2345" type="car" depart="2814.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2346" type="car" depart="2815.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="2347" type="car" depart="2816.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2348" type="car" depart="2817.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2349" type="car" depart="2818.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2350" type="car" depart="2820.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="2351" type="car" depart="2821.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2352" type="car" depart="2822.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2353" type="car" depart="2823.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="2354" type="car" depart="2824.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2355" type="car" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2356" type="car" depart="2827.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2357" type="car" depart="2828.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="2358" type="car" depart="2829.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2359" type="car" depart="2830.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2360" type="car" depart="2832.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2361" type="car" depart="2833.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2362" type="car" depart="2834.40" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2363" type="car" depart="2835.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="2364" type="car" depart="2836.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2365" type="car" depart="2838.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="2366" type="car" depart="2839.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="2367" type="car" depart="2840.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2368" type="car" depart="2841.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2369" type="car" depart="2842.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="2370" type="car" depart="2844.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2371" type="car" depart="2845.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2372" type="car" depart="2846.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2373" type="car" depart="2847.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2374" type="car" depart="2848.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="2375" type="car" depart="2850.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2376" type="car" depart="2851.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2377" type="car" depart="2852.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="2378" type="car" depart="2853.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="2379" type="car" depart="2854.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="2380" type="car" depart="2856.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2381" type="car" depart="2857.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2382" type="car" depart="2858.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2383" type="car" depart="2859.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2384" type="car" depart="2860.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="2385" type="car" depart="2862.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1"/>
    </vehicle>
    <vehicle id="2386" type="car" depart="2863.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="2387" type="car" depart="2864.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2388" type="car" depart="2865.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2389" type="car" depart="2866.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="2390" type="car" depart="2868.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2391" type="car" depart="2869.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="2392" type="car" depart="2870.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2393" type="car" depart="2871.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2394" type="car" depart="2872.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="2395" type="car" depart="2874.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2396" type="car" depart="2875.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2397" type="car" depart="2876.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2398" type="car" depart="2877.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2399" type="car" depart="2878.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2400" type="car" depart="2880.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2401" type="car" depart="2881.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2402" type="car" depart="2882.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2403" type="car" depart="2883.60" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2404" type="car" depart="2884.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="2405" type="car" depart="2886.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2406" type="car" depart="2887.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2407" type="car" depart="2888.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2408" type="car" depart="2889.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2409" type="car" depart="2890.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="2410" type="car" depart="2892.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="2411" type="car" depart="2893.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2412" type="car" depart="2894.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2413" type="car" depart="2895.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="2414" type="car" depart="2896.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2415" type="car" depart="2898.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2416" type="car" depart="2899.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2417" type="car" depart="2900.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2418" type="car" depart="2901.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="2419" type="car" depart="2902.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2420" type="car" depart="2904.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2421" type="car" depart="2905.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2422" type="car" depart="2906.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2423" type="car" depart="2907.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4C3"/>
    </vehicle>
    <vehicle id="2424" type="car" depart="2908.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="2425" type="car" depart="2910.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2426" type="car" depart="2911.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2427" type="car" depart="2912.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2428" type="car" depart="2913.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2429" type="car" depart="2914.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2430" type="car" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2431" type="car" depart="2917.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2432" type="car" depart="2918.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2433" type="car" depart="2919.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2434" type="car" depart="2920.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="2435" type="car" depart="2922.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2436" type="car" depart="2923.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2437" type="car" depart="2924.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2438" type="car" depart="2925.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2439" type="car" depart="2926.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2440" type="car" depart="2928.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2441" type="car" depart="2929.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2442" type="car" depart="2930.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="2443" type="car" depart="2931.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2444" type="car" depart="2932.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2445" type="car" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2446" type="car" depart="2935.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2447" type="car" depart="2936.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0E1"/>
    </vehicle>
    <vehicle id="2448" type="car" depart="2937.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="2449" type="car" depart="2938.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2450" type="car" depart="2940.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="2451" type="car" depart="2941.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2452" type="car" depart="2942.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2453" type="car" depart="2943.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2454" type="car" depart="2944.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2455" type="car" depart="2946.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2456" type="car" depart="2947.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2457" type="car" depart="2948.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2458" type="car" depart="2949.60" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2459" type="car" depart="2950.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="2460" type="car" depart="2952.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2461" type="car" depart="2953.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2462" type="car" depart="2954.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2463" type="car" depart="2955.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2464" type="car" depart="2956.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2465" type="car" depart="2958.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2466" type="car" depart="2959.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2467" type="car" depart="2960.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2468" type="car" depart="2961.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2469" type="car" depart="2962.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="2470" type="car" depart="2964.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="2471" type="car" depart="2965.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="2472" type="car" depart="2966.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2473" type="car" depart="2967.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2474" type="car" depart="2968.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2475" type="car" depart="2970.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="2476" type="car" depart="2971.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="2477" type="car" depart="2972.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2478" type="car" depart="2973.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="2479" type="car" depart="2974.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2480" type="car" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2481" type="car" depart="2977.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="2482" type="car" depart="2978.40" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2483" type="car" depart="2979.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2484" type="car" depart="2980.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2485" type="car" depart="2982.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2486" type="car" depart="2983.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2487" type="car" depart="2984.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2488" type="car" depart="2985.60" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2489" type="car" depart="2986.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="2490" type="car" depart="2988.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2491" type="car" depart="2989.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2492" type="car" depart="2990.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2493" type="car" depart="2991.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2494" type="car" depart="2992.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="2495" type="car" depart="2994.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="2496" type="car" depart="2995.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2497" type="car" depart="2996.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="2498" type="car" depart="2997.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2499" type="car" depart="2998.80" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2500" type="car" depart="3000.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2501" type="car" depart="3001.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="2502" type="car" depart="3002.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2503" type="car" depart="3003.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2504" type="car" depart="3004.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2505" type="car" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="2506" type="car" depart="3007.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2507" type="car" depart="3008.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2508" type="car" depart="3009.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2509" type="car" depart="3010.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2510" type="car" depart="3012.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2511" type="car" depart="3013.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2512" type="car" depart="3014.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2513" type="car" depart="3015.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2514" type="car" depart="3016.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2515" type="car" depart="3018.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2516" type="car" depart="3019.20" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="2517" type="car" depart="3020.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2518" type="car" depart="3021.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2519" type="car" depart="3022.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="2520" type="car" depart="3024.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2521" type="car" depart="3025.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2522" type="car" depart="3026.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2523" type="car" depart="3027.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="2524" type="car" depart="3028.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2525" type="car" depart="3030.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2526" type="car" depart="3031.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2527" type="car" depart="3032.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2528" type="car" depart="3033.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2529" type="car" depart="3034.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2530" type="car" depart="3036.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2531" type="car" depart="3037.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2532" type="car" depart="3038.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2533" type="car" depart="3039.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2534" type="car" depart="3040.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2535" type="car" depart="3042.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4"/>
    </vehicle>
    <vehicle id="2536" type="car" depart="3043.20" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2537" type="car" depart="3044.40" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2538" type="car" depart="3045.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2539" type="car" depart="3046.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2540" type="car" depart="3048.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="2541" type="car" depart="3049.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2542" type="car" depart="3050.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2543" type="car" depart="3051.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2544" type="car" depart="3052.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2545" type="car" depart="3054.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="2546" type="car" depart="3055.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2547" type="car" depart="3056.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2548" type="car" depart="3057.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2549" type="car" depart="3058.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="2550" type="car" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2551" type="car" depart="3061.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2552" type="car" depart="3062.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2553" type="car" depart="3063.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2554" type="car" depart="3064.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2555" type="car" depart="3066.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2556" type="car" depart="3067.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2557" type="car" depart="3068.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="2558" type="car" depart="3069.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="2559" type="car" depart="3070.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2560" type="car" depart="3072.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="2561" type="car" depart="3073.20" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2562" type="car" depart="3074.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2563" type="car" depart="3075.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2564" type="car" depart="3076.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2565" type="car" depart="3078.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2566" type="car" depart="3079.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2567" type="car" depart="3080.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2568" type="car" depart="3081.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2569" type="car" depart="3082.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="2570" type="car" depart="3084.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2571" type="car" depart="3085.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2572" type="car" depart="3086.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2573" type="car" depart="3087.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2574" type="car" depart="3088.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2575" type="car" depart="3090.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2576" type="car" depart="3091.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2577" type="car" depart="3092.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="2578" type="car" depart="3093.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2579" type="car" depart="3094.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2580" type="car" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="2581" type="car" depart="3097.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2582" type="car" depart="3098.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2583" type="car" depart="3099.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="2584" type="car" depart="3100.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2585" type="car" depart="3102.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2586" type="car" depart="3103.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2587" type="car" depart="3104.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2588" type="car" depart="3105.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2589" type="car" depart="3106.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2590" type="car" depart="3108.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="2591" type="car" depart="3109.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2592" type="car" depart="3110.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2593" type="car" depart="3111.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2594" type="car" depart="3112.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2595" type="car" depart="3114.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2596" type="car" depart="3115.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2597" type="car" depart="3116.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2598" type="car" depart="3117.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="2599" type="car" depart="3118.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2600" type="car" depart="3120.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2601" type="car" depart="3121.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2602" type="car" depart="3122.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2603" type="car" depart="3123.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="2604" type="car" depart="3124.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="2605" type="car" depart="3126.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2606" type="car" depart="3127.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2607" type="car" depart="3128.40" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="2608" type="car" depart="3129.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2609" type="car" depart="3130.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2610" type="car" depart="3132.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2611" type="car" depart="3133.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2612" type="car" depart="3134.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2613" type="car" depart="3135.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2614" type="car" depart="3136.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2615" type="car" depart="3138.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2616" type="car" depart="3139.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="2617" type="car" depart="3140.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2618" type="car" depart="3141.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2619" type="car" depart="3142.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2620" type="car" depart="3144.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2621" type="car" depart="3145.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2622" type="car" depart="3146.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2623" type="car" depart="3147.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1"/>
    </vehicle>
    <vehicle id="2624" type="car" depart="3148.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2625" type="car" depart="3150.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2626" type="car" depart="3151.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2627" type="car" depart="3152.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="2628" type="car" depart="3153.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2629" type="car" depart="3154.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2630" type="car" depart="3156.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2631" type="car" depart="3157.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2632" type="car" depart="3158.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2633" type="car" depart="3159.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2634" type="car" depart="3160.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2635" type="car" depart="3162.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2636" type="car" depart="3163.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2637" type="car" depart="3164.40" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2638" type="car" depart="3165.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2639" type="car" depart="3166.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2640" type="car" depart="3168.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2641" type="car" depart="3169.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2642" type="car" depart="3170.40" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2643" type="car" depart="3171.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2644" type="car" depart="3172.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="2645" type="car" depart="3174.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2646" type="car" depart="3175.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2647" type="car" depart="3176.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2648" type="car" depart="3177.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2649" type="car" depart="3178.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2650" type="car" depart="3180.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2651" type="car" depart="3181.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2652" type="car" depart="3182.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2653" type="car" depart="3183.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2654" type="car" depart="3184.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2655" type="car" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="2656" type="car" depart="3187.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2657" type="car" depart="3188.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="2658" type="car" depart="3189.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2659" type="car" depart="3190.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2660" type="car" depart="3192.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2661" type="car" depart="3193.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="2662" type="car" depart="3194.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2663" type="car" depart="3195.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2664" type="car" depart="3196.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2665" type="car" depart="3198.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2666" type="car" depart="3199.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2667" type="car" depart="3200.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2668" type="car" depart="3201.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="2669" type="car" depart="3202.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2670" type="car" depart="3204.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2671" type="car" depart="3205.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2672" type="car" depart="3206.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2673" type="car" depart="3207.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2674" type="car" depart="3208.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2675" type="car" depart="3210.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2676" type="car" depart="3211.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2677" type="car" depart="3212.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2678" type="car" depart="3213.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="2679" type="car" depart="3214.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2680" type="car" depart="3216.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2681" type="car" depart="3217.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2682" type="car" depart="3218.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="2683" type="car" depart="3219.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2684" type="car" depart="3220.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2685" type="car" depart="3222.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2686" type="car" depart="3223.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2687" type="car" depart="3224.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2688" type="car" depart="3225.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="2689" type="car" depart="3226.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2690" type="car" depart="3228.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2691" type="car" depart="3229.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2692" type="car" depart="3230.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="2693" type="car" depart="3231.60" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2694" type="car" depart="3232.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2695" type="car" depart="3234.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2696" type="car" depart="3235.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2697" type="car" depart="3236.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="2698" type="car" depart="3237.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="2699" type="car" depart="3238.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2700" type="car" depart="3240.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="2701" type="car" depart="3241.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2702" type="car" depart="3242.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2703" type="car" depart="3243.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2704" type="car" depart="3244.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="2705" type="car" depart="3246.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2706" type="car" depart="3247.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2707" type="car" depart="3248.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="2708" type="car" depart="3249.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2709" type="car" depart="3250.80" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2710" type="car" depart="3252.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2711" type="car" depart="3253.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2712" type="car" depart="3254.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="2713" type="car" depart="3255.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2714" type="car" depart="3256.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2715" type="car" depart="3258.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2716" type="car" depart="3259.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2717" type="car" depart="3260.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2718" type="car" depart="3261.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2719" type="car" depart="3262.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2720" type="car" depart="3264.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2721" type="car" depart="3265.20" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2722" type="car" depart="3266.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2723" type="car" depart="3267.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="2724" type="car" depart="3268.80" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="2725" type="car" depart="3270.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2726" type="car" depart="3271.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2727" type="car" depart="3272.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2728" type="car" depart="3273.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2729" type="car" depart="3274.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2730" type="car" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2731" type="car" depart="3277.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="2732" type="car" depart="3278.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2733" type="car" depart="3279.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2734" type="car" depart="3280.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2735" type="car" depart="3282.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2736" type="car" depart="3283.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="2737" type="car" depart="3284.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2738" type="car" depart="3285.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4E3"/>
    </vehicle>
    <vehicle id="2739" type="car" depart="3286.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2740" type="car" depart="3288.00" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2741" type="car" depart="3289.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="2742" type="car" depart="3290.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="2743" type="car" depart="3291.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2744" type="car" depart="3292.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2745" type="car" depart="3294.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2746" type="car" depart="3295.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2747" type="car" depart="3296.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="2748" type="car" depart="3297.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2749" type="car" depart="3298.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="2750" type="car" depart="3300.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2751" type="car" depart="3301.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="2752" type="car" depart="3302.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2753" type="car" depart="3303.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2754" type="car" depart="3304.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2755" type="car" depart="3306.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2756" type="car" depart="3307.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="2757" type="car" depart="3308.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2758" type="car" depart="3309.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2759" type="car" depart="3310.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2760" type="car" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2761" type="car" depart="3313.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2762" type="car" depart="3314.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2763" type="car" depart="3315.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2764" type="car" depart="3316.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2765" type="car" depart="3318.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2766" type="car" depart="3319.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2767" type="car" depart="3320.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2768" type="car" depart="3321.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2769" type="car" depart="3322.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2770" type="car" depart="3324.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2771" type="car" depart="3325.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2772" type="car" depart="3326.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2773" type="car" depart="3327.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2774" type="car" depart="3328.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2775" type="car" depart="3330.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2776" type="car" depart="3331.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="2777" type="car" depart="3332.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4C4"/>
    </vehicle>
    <vehicle id="2778" type="car" depart="3333.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2779" type="car" depart="3334.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2780" type="car" depart="3336.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2781" type="car" depart="3337.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2782" type="car" depart="3338.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2783" type="car" depart="3339.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2784" type="car" depart="3340.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2785" type="car" depart="3342.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2786" type="car" depart="3343.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2787" type="car" depart="3344.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2788" type="car" depart="3345.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="2789" type="car" depart="3346.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2790" type="car" depart="3348.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2791" type="car" depart="3349.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2792" type="car" depart="3350.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2793" type="car" depart="3351.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="2794" type="car" depart="3352.80" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2795" type="car" depart="3354.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="2796" type="car" depart="3355.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="2797" type="car" depart="3356.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2798" type="car" depart="3357.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="2799" type="car" depart="3358.80" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2800" type="car" depart="3360.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2801" type="car" depart="3361.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2802" type="car" depart="3362.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2803" type="car" depart="3363.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2804" type="car" depart="3364.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3C3"/>
    </vehicle>
    <vehicle id="2805" type="car" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="2806" type="car" depart="3367.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="2807" type="car" depart="3368.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2808" type="car" depart="3369.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2809" type="car" depart="3370.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2810" type="car" depart="3372.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2811" type="car" depart="3373.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="2812" type="car" depart="3374.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2813" type="car" depart="3375.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2814" type="car" depart="3376.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2815" type="car" depart="3378.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2816" type="car" depart="3379.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2817" type="car" depart="3380.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2818" type="car" depart="3381.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2819" type="car" depart="3382.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2820" type="car" depart="3384.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2821" type="car" depart="3385.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="2822" type="car" depart="3386.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="2823" type="car" depart="3387.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2824" type="car" depart="3388.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2825" type="car" depart="3390.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="2826" type="car" depart="3391.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2827" type="car" depart="3392.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2828" type="car" depart="3393.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2829" type="car" depart="3394.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="2830" type="car" depart="3396.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2831" type="car" depart="3397.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2832" type="car" depart="3398.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2833" type="car" depart="3399.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2834" type="car" depart="3400.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="2835" type="car" depart="3402.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2836" type="car" depart="3403.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="2837" type="car" depart="3404.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2838" type="car" depart="3405.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2839" type="car" depart="3406.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2840" type="car" depart="3408.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2841" type="car" depart="3409.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2842" type="car" depart="3410.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2843" type="car" depart="3411.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2844" type="car" depart="3412.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="2845" type="car" depart="3414.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2846" type="car" depart="3415.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="2847" type="car" depart="3416.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2848" type="car" depart="3417.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2849" type="car" depart="3418.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="2850" type="car" depart="3420.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2851" type="car" depart="3421.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2852" type="car" depart="3422.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2853" type="car" depart="3423.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="2854" type="car" depart="3424.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2855" type="car" depart="3426.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2856" type="car" depart="3427.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2857" type="car" depart="3428.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2858" type="car" depart="3429.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="2859" type="car" depart="3430.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2860" type="car" depart="3432.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2861" type="car" depart="3433.20" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2862" type="car" depart="3434.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2863" type="car" depart="3435.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2864" type="car" depart="3436.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2865" type="car" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="2866" type="car" depart="3439.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2867" type="car" depart="3440.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2868" type="car" depart="3441.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="2869" type="car" depart="3442.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="2870" type="car" depart="3444.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2871" type="car" depart="3445.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2872" type="car" depart="3446.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2873" type="car" depart="3447.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="2874" type="car" depart="3448.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2875" type="car" depart="3450.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="2876" type="car" depart="3451.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2877" type="car" depart="3452.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="2878" type="car" depart="3453.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2879" type="car" depart="3454.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2880" type="car" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2881" type="car" depart="3457.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="2882" type="car" depart="3458.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2883" type="car" depart="3459.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2884" type="car" depart="3460.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2885" type="car" depart="3462.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="2886" type="car" depart="3463.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2887" type="car" depart="3464.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="2888" type="car" depart="3465.60" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="2889" type="car" depart="3466.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2890" type="car" depart="3468.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="2891" type="car" depart="3469.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2892" type="car" depart="3470.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2893" type="car" depart="3471.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2894" type="car" depart="3472.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2895" type="car" depart="3474.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2896" type="car" depart="3475.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0E1"/>
    </vehicle>
    <vehicle id="2897" type="car" depart="3476.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2898" type="car" depart="3477.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="2899" type="car" depart="3478.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2900" type="car" depart="3480.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2901" type="car" depart="3481.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2902" type="car" depart="3482.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2903" type="car" depart="3483.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2904" type="car" depart="3484.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2905" type="car" depart="3486.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2906" type="car" depart="3487.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="2907" type="car" depart="3488.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2908" type="car" depart="3489.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="2909" type="car" depart="3490.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="2910" type="car" depart="3492.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2911" type="car" depart="3493.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2912" type="car" depart="3494.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="2913" type="car" depart="3495.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2914" type="car" depart="3496.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="2915" type="car" depart="3498.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2916" type="car" depart="3499.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2917" type="car" depart="3500.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2918" type="car" depart="3501.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2919" type="car" depart="3502.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="2920" type="car" depart="3504.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="2921" type="car" depart="3505.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2922" type="car" depart="3506.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2923" type="car" depart="3507.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2924" type="car" depart="3508.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2925" type="car" depart="3510.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="2926" type="car" depart="3511.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="2927" type="car" depart="3512.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2928" type="car" depart="3513.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="2929" type="car" depart="3514.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2930" type="car" depart="3516.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2931" type="car" depart="3517.20" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="2932" type="car" depart="3518.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2933" type="car" depart="3519.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2934" type="car" depart="3520.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2935" type="car" depart="3522.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2936" type="car" depart="3523.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="2937" type="car" depart="3524.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2938" type="car" depart="3525.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2939" type="car" depart="3526.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2940" type="car" depart="3528.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="2941" type="car" depart="3529.20" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2942" type="car" depart="3530.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2943" type="car" depart="3531.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2944" type="car" depart="3532.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="2945" type="car" depart="3534.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="2946" type="car" depart="3535.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="2947" type="car" depart="3536.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="2948" type="car" depart="3537.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2949" type="car" depart="3538.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2950" type="car" depart="3540.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2951" type="car" depart="3541.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="2952" type="car" depart="3542.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2953" type="car" depart="3543.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2954" type="car" depart="3544.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2955" type="car" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2956" type="car" depart="3547.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="2957" type="car" depart="3548.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2958" type="car" depart="3549.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2959" type="car" depart="3550.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2960" type="car" depart="3552.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="2961" type="car" depart="3553.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2962" type="car" depart="3554.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="2963" type="car" depart="3555.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2964" type="car" depart="3556.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="2965" type="car" depart="3558.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="2966" type="car" depart="3559.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="2967" type="car" depart="3560.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2968" type="car" depart="3561.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2969" type="car" depart="3562.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="2970" type="car" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2971" type="car" depart="3565.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="2972" type="car" depart="3566.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2973" type="car" depart="3567.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2974" type="car" depart="3568.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3C3"/>
    </vehicle>
    <vehicle id="2975" type="car" depart="3570.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2976" type="car" depart="3571.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2977" type="car" depart="3572.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2978" type="car" depart="3573.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2979" type="car" depart="3574.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="2980" type="car" depart="3576.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4A3"/>
    </vehicle>
    <vehicle id="2981" type="car" depart="3577.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2982" type="car" depart="3578.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2983" type="car" depart="3579.60" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2984" type="car" depart="3580.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="2985" type="car" depart="3582.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="2986" type="car" depart="3583.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="2987" type="car" depart="3584.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2988" type="car" depart="3585.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="2989" type="car" depart="3586.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="2990" type="car" depart="3588.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2991" type="car" depart="3589.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2992" type="car" depart="3590.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="2993" type="car" depart="3591.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="2994" type="car" depart="3592.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="2995" type="car" depart="3594.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2996" type="car" depart="3595.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="2997" type="car" depart="3596.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="2998" type="car" depart="3597.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="2999" type="car" depart="3598.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="3000" type="car" depart="3600.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
</routes>
