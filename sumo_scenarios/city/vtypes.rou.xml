<!-- Vehicle types of the city grid: IDM with the project's car and truck parameters
     (docs/DESIGN.md, paper Table 3), desired speeds spread by speedDev (cars 10 %,
     trucks 5 %), 10 % trucks; SUMO's LC2013 lane changing. -->
<routes>
    <vType id="car" vClass="passenger" carFollowModel="IDM" accel="1.13" decel="4" emergencyDecel="9"
           minGap="8.16" tau="1.13" maxSpeed="35.96" delta="4" length="4.24" speedDev="0.1"
           color="200,200,200"/>
    <vType id="truck" vClass="truck" carFollowModel="IDM" accel="1.5" decel="4" emergencyDecel="9"
           minGap="9.66" tau="1.72" maxSpeed="25" delta="4" length="11.82" speedDev="0.05"
           color="255,150,0"/>
    <vTypeDistribution id="mix" vTypes="car truck" probabilities="0.9 0.1"/>
</routes>
