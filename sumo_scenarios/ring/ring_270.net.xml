<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:56.231390+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_270.net.xml"/>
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

    <location netOffset="42.97,42.97" convBoundary="0.00,0.00,85.94,85.94" origBoundary="-42.97,-42.97,42.97,42.97" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="135.00" shape="0.00,42.97 0.83,34.59 3.27,26.53 7.24,19.10 12.59,12.59 19.10,7.24 26.53,3.27 34.59,0.83 42.97,0.00 51.36,0.83 59.42,3.27 66.85,7.24 73.36,12.59 78.70,19.10 82.67,26.53 85.12,34.59 85.94,42.97">
        <lane id="bottom_0" index="0" speed="30.00" length="135.00" shape="-1.59,42.81 -0.75,34.28 1.78,25.92 5.90,18.21 11.45,11.45 18.21,5.90 25.92,1.78 34.28,-0.75 42.97,-1.61 51.67,-0.75 60.03,1.78 67.74,5.90 74.50,11.45 80.04,18.21 84.16,25.91 86.70,34.28 87.53,42.81"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="135.00" shape="85.94,42.97 85.12,51.36 82.67,59.42 78.70,66.85 73.36,73.36 66.85,78.70 59.42,82.67 51.36,85.12 42.97,85.94 34.59,85.12 26.53,82.67 19.10,78.70 12.59,73.36 7.24,66.85 3.27,59.42 0.83,51.36 0.00,42.97">
        <lane id="top_0" index="0" speed="30.00" length="135.00" shape="87.53,43.13 86.70,51.67 84.16,60.04 80.04,67.74 74.50,74.50 67.74,80.04 60.04,84.16 51.67,86.70 42.97,87.55 34.28,86.70 25.91,84.16 18.21,80.04 11.45,74.50 5.90,67.74 1.78,60.03 -0.75,51.67 -1.59,43.13"/>
    </edge>

    <junction id="n0" type="priority" x="85.94" y="42.97" incLanes="bottom_0" intLanes="" shape="89.12,42.66 85.94,42.97 89.12,43.28 89.15,43.05 89.15,42.97 89.15,42.89 89.14,42.79">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="42.97" incLanes="top_0" intLanes="" shape="-3.18,43.29 0.00,42.97 -3.18,42.65 -3.21,42.89 -3.21,42.97 -3.21,43.05 -3.20,43.15">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
