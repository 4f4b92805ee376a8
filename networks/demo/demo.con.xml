<?xml version="1.0" encoding="UTF-8"?>
<!-- Pedestrian crossings over all four arms of the signalised junction C
     (other connections are guessed by netconvert). -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <crossing node="C" edges="W_C C_W"/>
    <crossing node="C" edges="C_E E_C"/>
    <crossing node="C" edges="N_C C_N"/>
    <crossing node="C" edges="S_C C_S"/>
</connections>
