<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:59.296295+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_300.net.xml"/>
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

    <location netOffset="47.75,47.75" convBoundary="0.00,0.00,95.49,95.49" origBoundary="-47.75,-47.75,47.75,47.75" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="150.00" shape="0.00,47.75 0.92,38.43 3.63,29.47 8.05,21.22 13.98,13.98 21.22,8.05 29.47,3.63 38.43,0.92 47.75,0.00 57.06,0.92 66.02,3.63 74.27,8.05 81.51,13.98 87.45,21.22 91.86,29.47 94.57,38.43 95.49,47.75">
        <lane id="bottom_0" index="0" speed="30.00" length="150.00" shape="-1.59,47.59 -0.66,38.12 2.14,28.85 6.71,20.33 12.84,12.84 20.33,6.71 28.85,2.14 38.12,-0.66 47.75,-1.61 57.37,-0.66 66.64,2.14 75.16,6.71 82.65,12.84 88.79,20.33 93.35,28.86 96.15,38.12 97.08,47.59"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="150.00" shape="95.49,47.75 94.57,57.06 91.86,66.02 87.45,74.27 81.51,81.51 74.27,87.45 66.02,91.86 57.06,94.57 47.75,95.49 38.43,94.57 29.47,91.86 21.22,87.45 13.98,81.51 8.05,74.27 3.63,66.02 0.92,57.06 0.00,47.75">
        <lane id="top_0" index="0" speed="30.00" length="150.00" shape="97.08,47.91 96.15,57.37 93.35,66.63 88.79,75.16 82.65,82.65 75.16,88.79 66.63,93.35 57.37,96.15 47.75,97.10 38.12,96.15 28.86,93.35 20.33,88.79 12.84,82.65 6.71,75.16 2.14,66.64 -0.66,57.37 -1.59,47.91"/>
    </edge>

    <junction id="n0" type="priority" x="95.49" y="47.75" incLanes="bottom_0" intLanes="" shape="98.67,47.44 95.49,47.75 98.67,48.06 98.70,47.83 98.70,47.75 98.70,47.67 98.69,47.57">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="47.75" incLanes="top_0" intLanes="" shape="-3.18,48.06 0.00,47.75 -3.18,47.44 -3.21,47.67 -3.21,47.75 -3.21,47.83 -3.20,47.93">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
