<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15 11:21:31 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="n.nod.xml"/>
        <edge-files value="n.edg.xml"/>
        <type-files value="n.typ.xml"/>
    </input>

    <output>
        <output-file value="n.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-30.00,0.00,40.00,0.00" origBoundary="-30.00,0.00,40.00,0.00" projParameter="!"/>

    <type id="approach" numLanes="1" speed="27.78"/>
    <type id="bridge" numLanes="1" speed="27.78"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="27.78" length="3.00" shape="-1.50,-1.60 1.50,-1.60"/>
    </edge>

    <edge id="ab" from="a" to="b" priority="-1" type="approach">
        <lane id="ab_0" index="0" speed="27.78" length="28.50" shape="-30.00,-1.60 -1.50,-1.60"/>
    </edge>
    <edge id="bc" from="b" to="c" priority="-1" type="bridge">
        <lane id="bc_0" index="0" speed="27.78" length="38.50" shape="1.50,-1.60 40.00,-1.60"/>
    </edge>
    <edge id="cb" from="c" to="b" priority="-1" type="bridge">
        <lane id="cb_0" index="0" speed="27.78" length="38.50" shape="40.00,1.60 1.50,1.60"/>
    </edge>

    <junction id="a" type="dead_end" x="-30.00" y="0.00" incLanes="" intLanes="" shape="-30.00,0.00 -30.00,-3.20"/>
    <junction id="b" type="priority" x="0.00" y="0.00" incLanes="cb_0 ab_0" intLanes=":b_0_0" shape="1.50,3.20 1.50,-3.20 -1.50,-3.20 -1.50,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="c" type="dead_end" x="40.00" y="0.00" incLanes="bc_0" intLanes="" shape="40.00,0.00 40.00,-3.20 40.00,0.00"/>

    <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>

    <connection from=":b_0" to="bc" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
