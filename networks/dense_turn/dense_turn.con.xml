<?xml version="1.0" encoding="UTF-8"?>
<!-- The westbound approach: right turn only from the outer lane (0), straight
     from both, left only from the inner lane (1). -->
<connections>
    <connection from="wc" to="cs" fromLane="0" toLane="0"/>
    <connection from="wc" to="ce" fromLane="0" toLane="0"/>
    <connection from="wc" to="ce" fromLane="1" toLane="1"/>
    <connection from="wc" to="cn" fromLane="1" toLane="1"/>
</connections>
