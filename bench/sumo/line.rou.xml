<?xml version="1.0" encoding="UTF-8"?>
<!-- 400 ICE1 one every 30 s from speed 0 with the front at 360 m, to the end of the line.
     SUMO's rail model (carFollowModel Rail, trainType ICE1) takes traction and resistance from its
     built-in ICE1 tables; length, maximum speed and deceleration are given as the Java program has them. -->
<routes>
    <vType id="ICE1" vClass="rail_fast" carFollowModel="Rail" trainType="ICE1"
           length="358" maxSpeed="69.44444444444444" decel="0.5" emergencyDecel="0.8" minGap="5"/>
    <route id="through" edges="line"/>
    <flow id="ice" type="ICE1" route="through" begin="0" period="30" number="400"
          departSpeed="0" departPos="360" departLane="0" arrivalPos="max"/>
</routes>
