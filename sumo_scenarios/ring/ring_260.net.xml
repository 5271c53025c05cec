<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:39:00.487669+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_260.net.xml"/>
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

    <location netOffset="41.38,41.38" convBoundary="0.00,0.00,82.76,82.76" origBoundary="-41.38,-41.38,41.38,41.38" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="130.00" shape="0.00,41.38 0.79,33.31 3.15,25.54 6.97,18.39 12.12,12.12 18.39,6.97 25.54,3.15 33.31,0.79 41.38,0.00 49.45,0.79 57.22,3.15 64.37,6.97 70.64,12.12 75.79,18.39 79.61,25.54 81.96,33.31 82.76,41.38">
        <lane id="bottom_0" index="0" speed="30.00" length="130.00" shape="-1.59,41.22 -0.79,33.00 1.66,24.92 5.63,17.50 10.98,10.98 17.50,5.63 24.92,1.66 33.00,-0.79 41.38,-1.61 49.76,-0.79 57.84,1.66 65.26,5.63 71.78,10.98 77.13,17.50 81.10,24.93 83.54,33.00 84.35,41.22"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="130.00" shape="82.76,41.38 81.96,49.45 79.61,57.22 75.79,64.37 70.64,70.64 64.37,75.79 57.22,79.61 49.45,81.96 41.38,82.76 33.31,81.96 25.54,79.61 18.39,75.79 12.12,70.64 6.97,64.37 3.15,57.22 0.79,49.45 0.00,41.38">
        <lane id="top_0" index="0" speed="30.00" length="130.00" shape="84.35,41.54 83.54,49.76 81.10,57.83 77.13,65.26 71.78,71.78 65.26,77.13 57.83,81.10 49.76,83.54 41.38,84.37 33.00,83.54 24.93,81.10 17.50,77.13 10.98,71.78 5.63,65.26 1.66,57.84 -0.79,49.76 -1.59,41.54"/>
    </edge>

    <junction id="n0" type="priority" x="82.76" y="41.38" incLanes="bottom_0" intLanes="" shape="85.94,41.06 82.76,41.38 85.94,41.70 85.97,41.46 85.97,41.38 85.97,41.30 85.96,41.20">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="41.38" incLanes="top_0" intLanes="" shape="-3.18,41.69 0.00,41.38 -3.18,41.07 -3.21,41.30 -3.21,41.38 -3.21,41.46 -3.20,41.56">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
