<?xml version="1.0" encoding="UTF-8"?>
<!-- Car suddenly entering the roadway: a two-lane one-way road with a driveway
     joining from the south at J. -->
<nodes>
    <node id="A" x="0.0"   y="0.0"   type="priority"/>
    <node id="J" x="300.0" y="0.0"   type="priority"/>
    <node id="B" x="700.0" y="0.0"   type="priority"/>
    <node id="D" x="300.0" y="-60.0" type="priority"/>
</nodes>
