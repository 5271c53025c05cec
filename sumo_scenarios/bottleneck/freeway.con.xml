<!-- Lane connections: mainline lanes 0,1 -> merge lanes 1,2; ramp -> merge lane 0 (the
     acceleration lane, no successor); merge lanes 1,2 -> down lanes 0,1. -->
<connections>
    <connection from="up" to="merge" fromLane="0" toLane="1"/>
    <connection from="up" to="merge" fromLane="1" toLane="2"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0"/>
    <connection from="merge" to="down" fromLane="1" toLane="0"/>
    <connection from="merge" to="down" fromLane="2" toLane="1"/>
</connections>
