<routes>
    <vType id="human" carFollowModel="IDM" accel="1" decel="1.5" emergencyDecel="9" minGap="2" tau="1" maxSpeed="30" delta="4" length="5"  speedDev="0" sigma="0"/>
    <vType id="truck" vClass="truck" carFollowModel="IDM" accel="0.8" decel="1.5" emergencyDecel="9" minGap="3" tau="1.5" maxSpeed="25" delta="4" length="12"  speedDev="0" sigma="0"/>
    <vType id="cav" carFollowModel="IDM" accel="1" decel="1.5" emergencyDecel="9" minGap="2" tau="1" maxSpeed="30" delta="4" length="5"  speedDev="0" sigma="0" color="0,120,255"/>
    <route id="from_top" edges="top bottom" repeat="1000"/>
    <route id="from_bottom" edges="bottom top" repeat="1000"/>
    <vehicle id="v00" type="cav" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v01" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v02" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v03" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v04" type="truck" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v05" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v06" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v07" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v08" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v09" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v10" type="human" route="from_top" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v11" type="cav" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v12" type="truck" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v13" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v14" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v15" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v16" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v17" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v18" type="truck" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v19" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v20" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
    <vehicle id="v21" type="human" route="from_bottom" depart="0" departPos="random_free" departSpeed="0"/>
</routes>
