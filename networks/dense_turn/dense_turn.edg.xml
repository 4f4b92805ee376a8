<?xml version="1.0" encoding="UTF-8"?>
<!-- Every arm two lanes each way, 50 km/h. Edge ids: <from><to> in lower case. -->
<edges>
    <edge id="wc" from="W" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="cw" from="C" to="W" numLanes="2" speed="13.89" priority="2"/>
    <edge id="ce" from="C" to="E" numLanes="2" speed="13.89" priority="2"/>
    <edge id="ec" from="E" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="nc" from="N" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="cn" from="C" to="N" numLanes="2" speed="13.89" priority="2"/>
    <edge id="sc" from="S" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="cs" from="C" to="S" numLanes="2" speed="13.89" priority="2"/>
</edges>
