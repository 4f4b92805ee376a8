<?xml version="1.0" encoding="UTF-8"?>
<!-- Two dead-end roads side by side (tests/experiments/insertion_contact_test.cc):
     "exit" (B to C) starts where the ego, placed on "side" and turned across,
     covers it with its body. -->
<nodes>
  <node id="B" x="0.0" y="0.0"/>
  <node id="C" x="100.0" y="0.0"/>
  <node id="D" x="-30.0" y="3.2"/>
  <node id="E" x="100.0" y="3.2"/>
</nodes>
