<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:51.545075+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_220.net.xml"/>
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

    <location netOffset="35.01,35.01" convBoundary="0.00,0.00,70.03,70.03" origBoundary="-35.01,-35.01,35.01,35.01" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="110.00" shape="0.00,35.01 0.67,28.18 2.66,21.61 5.90,15.56 10.25,10.25 15.56,5.90 21.61,2.66 28.18,0.67 35.01,0.00 41.84,0.67 48.41,2.66 54.47,5.90 59.77,10.25 64.13,15.56 67.36,21.61 69.35,28.18 70.03,35.01">
        <lane id="bottom_0" index="0" speed="30.00" length="110.00" shape="-1.59,34.85 -0.91,27.87 1.17,20.99 4.56,14.67 9.11,9.11 14.67,4.56 20.99,1.17 27.87,-0.91 35.01,-1.61 42.15,-0.91 49.03,1.17 55.36,4.56 60.91,9.11 65.47,14.67 68.85,21.00 70.93,27.87 71.62,34.85"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="110.00" shape="70.03,35.01 69.35,41.84 67.36,48.41 64.13,54.47 59.77,59.77 54.47,64.13 48.41,67.36 41.84,69.35 35.01,70.03 28.18,69.35 21.61,67.36 15.56,64.13 10.25,59.77 5.90,54.47 2.66,48.41 0.67,41.84 0.00,35.01">
        <lane id="top_0" index="0" speed="30.00" length="110.00" shape="71.62,35.17 70.93,42.15 68.85,49.02 65.47,55.36 60.91,60.91 55.36,65.47 49.02,68.85 42.15,70.93 35.01,71.64 27.87,70.93 21.00,68.85 14.67,65.47 9.11,60.91 4.56,55.36 1.17,49.03 -0.91,42.15 -1.59,35.17"/>
    </edge>

    <junction id="n0" type="priority" x="70.03" y="35.01" incLanes="bottom_0" intLanes="" shape="73.21,34.69 70.03,35.01 73.21,35.33 73.24,35.09 73.24,35.01 73.24,34.93 73.23,34.83">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="35.01" incLanes="top_0" intLanes="" shape="-3.18,35.32 0.00,35.01 -3.18,34.70 -3.21,34.93 -3.21,35.01 -3.21,35.09 -3.20,35.19">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
