<?xml version="1.0" encoding="UTF-8"?>
<!-- Sudden stop at high speed: a straight 2 km, three-lane one-way highway. -->
<nodes>
    <node id="h0" x="0.0"    y="0.0" type="priority"/>
    <node id="h1" x="1000.0" y="0.0" type="priority"/>
    <node id="h2" x="2000.0" y="0.0" type="priority"/>
</nodes>
