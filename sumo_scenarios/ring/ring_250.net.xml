<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:54.027800+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_250.net.xml"/>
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

    <location netOffset="39.79,39.79" convBoundary="0.00,0.00,79.58,79.58" origBoundary="-39.79,-39.79,39.79,39.79" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="125.00" shape="0.00,39.79 0.77,32.03 3.03,24.56 6.71,17.68 11.65,11.65 17.68,6.71 24.56,3.03 32.03,0.77 39.79,0.00 47.55,0.77 55.02,3.03 61.89,6.71 67.92,11.65 72.87,17.68 76.55,24.56 78.81,32.03 79.58,39.79">
        <lane id="bottom_0" index="0" speed="30.00" length="125.00" shape="-1.59,39.63 -0.81,31.72 1.54,23.95 5.37,16.79 10.51,10.51 16.79,5.37 23.95,1.54 31.72,-0.81 39.79,-1.61 47.86,-0.81 55.64,1.54 62.78,5.37 69.06,10.51 74.21,16.79 78.04,23.95 80.39,31.72 81.17,39.63"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="125.00" shape="79.58,39.79 78.81,47.55 76.55,55.02 72.87,61.89 67.92,67.92 61.89,72.87 55.02,76.55 47.55,78.81 39.79,79.58 32.03,78.81 24.56,76.55 17.68,72.87 11.65,67.92 6.71,61.89 3.03,55.02 0.77,47.55 0.00,39.79">
        <lane id="top_0" index="0" speed="30.00" length="125.00" shape="81.17,39.95 80.39,47.86 78.04,55.64 74.21,62.78 69.06,69.06 62.78,74.21 55.64,78.04 47.86,80.39 39.79,81.19 31.72,80.39 23.95,78.04 16.79,74.21 10.51,69.06 5.37,62.78 1.54,55.64 -0.81,47.86 -1.59,39.95"/>
    </edge>

    <junction id="n0" type="priority" x="79.58" y="39.79" incLanes="bottom_0" intLanes="" shape="82.76,39.47 79.58,39.79 82.76,40.11 82.79,39.87 82.79,39.79 82.79,39.71 82.78,39.61">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="39.79" incLanes="top_0" intLanes="" shape="-3.18,40.11 0.00,39.79 -3.18,39.47 -3.21,39.71 -3.21,39.79 -3.21,39.87 -3.20,39.97">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
