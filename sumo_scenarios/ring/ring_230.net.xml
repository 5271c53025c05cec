<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T13:38:52.417686+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_230.net.xml"/>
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

    <location netOffset="36.61,36.61" convBoundary="0.00,0.00,73.21,73.21" origBoundary="-36.61,-36.61,36.61,36.61" projParameter="!"/>

    <edge id="bottom" from="n1" to="n0" priority="-1" length="115.00" shape="0.00,36.61 0.70,29.47 2.79,22.60 6.17,16.27 10.72,10.72 16.27,6.17 22.60,2.79 29.47,0.70 36.61,0.00 43.75,0.70 50.61,2.79 56.94,6.17 62.49,10.72 67.04,16.27 70.42,22.60 72.51,29.47 73.21,36.61">
        <lane id="bottom_0" index="0" speed="30.00" length="115.00" shape="-1.59,36.45 -0.88,29.16 1.30,21.98 4.83,15.38 9.58,9.58 15.38,4.83 21.98,1.30 29.16,-0.88 36.61,-1.61 44.06,-0.88 51.23,1.30 57.83,4.83 63.63,9.58 68.38,15.38 71.91,21.98 74.09,29.16 74.80,36.45"/>
    </edge>
    <edge id="top" from="n0" to="n1" priority="-1" length="115.00" shape="73.21,36.61 72.51,43.75 70.42,50.61 67.04,56.94 62.49,62.49 56.94,67.04 50.61,70.42 43.75,72.51 36.61,73.21 29.47,72.51 22.60,70.42 16.27,67.04 10.72,62.49 6.17,56.94 2.79,50.61 0.70,43.75 0.00,36.61">
        <lane id="top_0" index="0" speed="30.00" length="115.00" shape="74.80,36.77 74.09,44.06 71.91,51.23 68.38,57.83 63.63,63.63 57.83,68.38 51.23,71.91 44.06,74.09 36.61,74.82 29.16,74.09 21.98,71.91 15.38,68.38 9.58,63.63 4.83,57.83 1.30,51.23 -0.88,44.06 -1.59,36.77"/>
    </edge>

    <junction id="n0" type="priority" x="73.21" y="36.61" incLanes="bottom_0" intLanes="" shape="76.39,36.30 73.21,36.61 76.39,36.92 76.42,36.69 76.42,36.61 76.42,36.53 76.41,36.43">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="36.61" incLanes="top_0" intLanes="" shape="-3.18,36.92 0.00,36.61 -3.18,36.30 -3.21,36.53 -3.21,36.61 -3.21,36.69 -3.20,36.79">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="bottom" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
