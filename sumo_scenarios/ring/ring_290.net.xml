<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:58.235909+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_290.net.xml"/>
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

    <location netOffset="46.16,46.16" convBoundary="0.00,0.00,92.31,92.31" origBoundary="-46.16,-46.16,46.16,46.16" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="145.00" shape="0.00,46.16 0.89,37.15 3.51,28.49 7.78,20.51 13.52,13.52 20.51,7.78 28.49,3.51 37.15,0.89 46.16,0.00 55.16,0.89 63.82,3.51 71.80,7.78 78.79,13.52 84.53,20.51 88.80,28.49 91.42,37.15 92.31,46.16">
        <lane id="bottom_0" index="0" speed="30.00" length="145.00" shape="-1.59,46.00 -0.69,36.84 2.02,27.87 6.44,19.62 12.38,12.38 19.62,6.44 27.87,2.02 36.84,-0.69 46.16,-1.61 55.47,-0.69 64.44,2.02 72.69,6.44 79.93,12.38 85.87,19.62 90.29,27.87 93.00,36.84 93.90,46.00"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="145.00" shape="92.31,46.16 91.42,55.16 88.80,63.82 84.53,71.80 78.79,78.79 71.80,84.53 63.82,88.80 55.16,91.42 46.16,92.31 37.15,91.42 28.49,88.80 20.51,84.53 13.52,78.79 7.78,71.80 3.51,63.82 0.89,55.16 0.00,46.16">
        <lane id="top_0" index="0" speed="30.00" length="145.00" shape="93.90,46.32 93.00,55.47 90.29,64.44 85.87,72.69 79.93,79.93 72.69,85.87 64.44,90.29 55.47,93.00 46.16,93.92 36.84,93.00 27.87,90.29 19.62,85.87 12.38,79.93 6.44,72.69 2.02,64.44 -0.69,55.47 -1.59,46.32"/>
    </edge>

    <junction id="n0" type="priority" x="92.31" y="46.16" incLanes="bottom_0" intLanes="" shape="95.49,45.85 92.31,46.16 95.49,46.47 95.52,46.24 95.52,46.16 95.52,46.08 95.51,45.98">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="46.16" incLanes="top_0" intLanes="" shape="-3.18,46.47 0.00,46.16 -3.18,45.85 -3.21,46.08 -3.21,46.16 -3.21,46.24 -3.20,46.34">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
