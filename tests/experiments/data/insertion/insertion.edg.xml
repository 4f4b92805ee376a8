<?xml version="1.0" encoding="UTF-8"?>
<edges>
  <edge id="exit" from="B" to="C" numLanes="1" speed="13.89"/>
  <edge id="side" from="D" to="E" numLanes="1" speed="13.89"/>
</edges>
