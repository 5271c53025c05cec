<!-- Edges: a 2-lane mainline (30 m/s = 108 km/h), a 1-lane ramp (20 m/s) joining a 250 m
     acceleration lane (lane 0 of 'merge', which ends at E: ramp traffic must change lanes). -->
<edges>
    <edge id="up" from="A" to="M" numLanes="2" speed="30"/>
    <edge id="ramp" from="R" to="M" numLanes="1" speed="20"/>
    <edge id="merge" from="M" to="E" numLanes="3" speed="30"/>
    <edge id="down" from="E" to="F" numLanes="2" speed="30"/>
</edges>
