<?xml version="1.0" encoding="UTF-8"?>
<!-- One edge of one lane, for trains only. Its speed is above the ICE1's 250 km/h, so that the train's
     own maximum decides, as on our line without a limit. -->
<edges>
    <edge id="line" from="west" to="east" numLanes="1" speed="70.0" allow="rail rail_electric rail_fast"/>
</edges>
