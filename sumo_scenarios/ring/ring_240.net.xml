<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:53.250322+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_240.net.xml"/>
    </output>

    <junctions>
        <no-internal-links value="true"/>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="38.20,38.20" convBoundary="0.00,0.00,76.39,76.39" origBoundary="-38.20,-38.20,38.20,38.20" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="120.00" shape="0.00,38.20 0.73,30.74 2.91,23.58 6.44,16.98 11.19,11.19 16.98,6.44 23.58,2.91 30.74,0.73 38.20,0.00 45.65,0.73 52.81,2.91 59.42,6.44 65.21,11.19 69.96,16.98 73.49,23.58 75.66,30.74 76.39,38.20">
        <lane id="bottom_0" index="0" speed="30.00" length="120.00" shape="-1.59,38.04 -0.85,30.43 1.43,22.96 5.10,16.09 10.05,10.05 16.09,5.10 22.96,1.43 30.43,-0.85 38.20,-1.61 45.96,-0.85 53.43,1.42 60.31,5.10 66.35,10.05 71.30,16.09 74.98,22.96 77.24,30.43 77.98,38.04"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="120.00" shape="76.39,38.20 75.66,45.65 73.49,52.81 69.96,59.42 65.21,65.21 59.42,69.96 52.81,73.49 45.65,75.66 38.20,76.39 30.74,75.66 23.58,73.49 16.98,69.96 11.19,65.21 6.44,59.42 2.91,52.81 0.73,45.65 0.00,38.20">
        <lane id="top_0" index="0" speed="30.00" length="120.00" shape="77.98,38.36 77.24,45.96 74.98,53.42 71.30,60.31 66.35,66.35 60.31,71.30 53.42,74.98 45.96,77.24 38.20,78.00 30.43,77.24 22.96,74.98 16.09,71.30 10.05,66.35 5.10,60.31 1.42,53.43 -0.85,45.96 -1.59,38.36"/>
    </edge>

    <junction id="n0" type="priority" x="76.39" y="38.20" incLanes="bottom_0" intLanes="" shape="79.57,37.89 76.39,38.20 79.57,38.51 79.60,38.28 79.60,38.20 79.60,38.12 79.59,38.02">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="38.20" incLanes="top_0" intLanes="" shape="-3.18,38.51 -0.00,38.20 -3.18,37.89 -3.21,38.12 -3.21,38.20 -3.21,38.28 -3.20,38.38">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
