<net
  version="1.9"><edge
 id="a"	from="p" to="q"  /></net>