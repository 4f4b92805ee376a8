<net><junction id="A" type="priority" x="0" y="0"/><junction id="B" type="priority" x="10" y="0"/>
<edge id="e" from="A" to="B"><lane id="e_0" index="1e10" speed="1" length="10" shape="0,0 10,0"/></edge></net>
