<nodes>
    <node id="n0" x="41.380" y="0"/>
    <node id="n1" x="-41.380" y="0"/>
</nodes>
