<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T02:31:24.017168+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="freeway.nod.xml"/>
        <edge-files value="freeway.edg.xml"/>
        <connection-files value="freeway.con.xml"/>
    </input>

    <output>
        <output-file value="freeway.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,80.00" convBoundary="0.00,0.00,2750.00,80.00" origBoundary="0.00,-80.00,2750.00,0.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="30.00" length="8.00" shape="1746.00,75.20 1754.00,75.20"/>
        <lane id=":E_0_1" index="1" speed="30.00" length="8.00" shape="1746.00,78.40 1754.00,78.40"/>
    </edge>
    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="25.00" length="3.41" shape="1474.56,71.56 1475.54,71.81 1476.22,71.94 1476.91,71.99 1477.92,72.00"/>
    </edge>
    <edge id=":M_1" function="internal">
        <lane id=":M_1_0" index="0" speed="30.00" length="3.42" shape="1474.50,75.20 1477.92,75.20"/>
        <lane id=":M_1_1" index="1" speed="30.00" length="3.42" shape="1474.50,78.40 1477.92,78.40"/>
    </edge>

    <edge id="down" from="E" to="F" priority="-1">
        <lane id="down_0" index="0" speed="30.00" length="996.00" shape="1754.00,75.20 2750.00,75.20"/>
        <lane id="down_1" index="1" speed="30.00" length="996.00" shape="1754.00,78.40 2750.00,78.40"/>
    </edge>
    <edge id="merge" from="M" to="E" priority="-1">
        <lane id="merge_0" index="0" speed="30.00" length="268.08" acceleration="1" shape="1477.92,72.00 1746.00,72.00"/>
        <lane id="merge_1" index="1" speed="30.00" length="268.08" shape="1477.92,75.20 1746.00,75.20"/>
        <lane id="merge_2" index="2" speed="30.00" length="268.08" shape="1477.92,78.40 1746.00,78.40"/>
    </edge>
    <edge id="ramp" from="R" to="M" priority="-1">
        <lane id="ramp_0" index="0" speed="20.00" length="283.73" shape="1200.41,-1.55 1474.56,71.56"/>
    </edge>
    <edge id="up" from="A" to="M" priority="-1">
        <lane id="up_0" index="0" speed="30.00" length="1474.50" shape="0.00,75.20 1474.50,75.20"/>
        <lane id="up_1" index="1" speed="30.00" length="1474.50" shape="0.00,78.40 1474.50,78.40"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,73.60"/>
    <junction id="E" type="priority" x="1750.00" y="80.00" incLanes="merge_0 merge_1 merge_2" intLanes=":E_0_0 :E_0_1" shape="1754.00,80.00 1754.00,73.60 1750.97,72.77 1749.03,71.23 1747.79,70.64 1746.00,70.40 1746.00,80.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="F" type="dead_end" x="2750.00" y="80.00" incLanes="down_0 down_1" intLanes="" shape="2750.00,73.60 2750.00,80.00"/>
    <junction id="M" type="priority" x="1500.00" y="80.00" incLanes="ramp_0 up_0 up_1" intLanes=":M_0_0 :M_1_0 :M_1_1" shape="1477.92,80.00 1477.92,70.40 1476.81,70.38 1476.43,70.35 1476.04,70.28 1475.58,70.18 1474.97,70.01 1474.15,73.11 1474.50,73.60 1474.50,80.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="R" type="dead_end" x="1200.00" y="0.00" incLanes="" intLanes="" shape="1200.00,-0.00 1200.82,-3.09"/>

    <connection from="merge" to="down" fromLane="1" toLane="0" via=":E_0_0" dir="s" state="M"/>
    <connection from="merge" to="down" fromLane="2" toLane="1" via=":E_0_1" dir="s" state="M"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0" via=":M_0_0" dir="s" state="M"/>
    <connection from="up" to="merge" fromLane="0" toLane="1" via=":M_1_0" dir="s" state="M"/>
    <connection from="up" to="merge" fromLane="1" toLane="2" via=":M_1_1" dir="s" state="M"/>

    <connection from=":E_0" to="down" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_0" to="down" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":M_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>

</net>
