<?xml version="1.0" encoding="UTF-8"?>
<!-- The two ends of the 100 km single track of issue 11 (netconvert input). -->
<nodes>
    <node id="west" x="0.0" y="0.0"/>
    <node id="east" x="100000.0" y="0.0"/>
</nodes>
