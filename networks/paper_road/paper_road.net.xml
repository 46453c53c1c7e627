<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T19:53:15.389966+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="paper_road.nod.xml"/>
        <edge-files value="paper_road.edg.xml"/>
    </input>

    <output>
        <output-file value="paper_road.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00" projParameter="!"/>

    <edge id="eastbound" from="west" to="east" priority="-1">
        <lane id="eastbound_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="westbound" from="east" to="west" priority="-1">
        <lane id="westbound_0" index="0" speed="13.89" length="100.00" shape="100.00,1.60 0.00,1.60"/>
    </edge>

    <junction id="east" type="dead_end" x="100.00" y="0.00" incLanes="eastbound_0" intLanes="" shape="100.00,0.00 100.00,-3.20 100.00,0.00"/>
    <junction id="west" type="dead_end" x="0.00" y="0.00" incLanes="westbound_0" intLanes="" shape="0.00,0.00 0.00,3.20 0.00,0.00"/>

</net>
