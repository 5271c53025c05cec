<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:57.044102+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_280.net.xml"/>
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

    <location netOffset="44.56,44.56" convBoundary="0.00,0.00,89.13,89.13" origBoundary="-44.56,-44.56,44.56,44.56" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="140.00" shape="0.00,44.56 0.86,35.87 3.39,27.51 7.51,19.80 13.05,13.05 19.80,7.51 27.51,3.39 35.87,0.86 44.56,0.00 53.26,0.86 61.62,3.39 69.32,7.51 76.07,13.05 81.62,19.80 85.73,27.51 88.27,35.87 89.13,44.56">
        <lane id="bottom_0" index="0" speed="30.00" length="140.00" shape="-1.59,44.40 -0.72,35.56 1.90,26.90 6.17,18.91 11.91,11.91 18.91,6.17 26.90,1.90 35.56,-0.72 44.56,-1.61 53.57,-0.72 62.24,1.90 70.21,6.17 77.21,11.91 82.96,18.91 87.22,26.90 89.85,35.56 90.72,44.40"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="140.00" shape="89.13,44.56 88.27,53.26 85.73,61.62 81.62,69.32 76.07,76.07 69.32,81.62 61.62,85.73 53.26,88.27 44.56,89.13 35.87,88.27 27.51,85.73 19.80,81.62 13.05,76.07 7.51,69.32 3.39,61.62 0.86,53.26 0.00,44.56">
        <lane id="top_0" index="0" speed="30.00" length="140.00" shape="90.72,44.72 89.85,53.57 87.22,62.24 82.96,70.21 77.21,77.21 70.21,82.96 62.24,87.22 53.57,89.85 44.56,90.74 35.56,89.85 26.90,87.22 18.91,82.96 11.91,77.21 6.17,70.21 1.90,62.24 -0.72,53.57 -1.59,44.72"/>
    </edge>

    <junction id="n0" type="priority" x="89.13" y="44.56" incLanes="bottom_0" intLanes="" shape="92.31,44.24 89.13,44.56 92.31,44.87 92.34,44.64 92.34,44.56 92.34,44.48 92.33,44.38">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="44.56" incLanes="top_0" intLanes="" shape="-3.18,44.87 0.00,44.56 -3.18,44.24 -3.21,44.48 -3.21,44.56 -3.21,44.64 -3.20,44.74">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
