<!-- Freeway with an on-ramp: nodes [m]. Build the net with build_net.sh (netconvert). -->
<nodes>
    <node id="A" x="0" y="0"/>        <!-- upstream end of the mainline -->
    <node id="R" x="1200" y="-80"/>   <!-- start of the on-ramp -->
    <node id="M" x="1500" y="0"/>     <!-- ramp nose: the acceleration lane begins -->
    <node id="E" x="1750" y="0"/>     <!-- end of the acceleration lane -->
    <node id="F" x="2750" y="0"/>     <!-- downstream end -->
</nodes>
