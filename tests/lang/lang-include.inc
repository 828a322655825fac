// Included by include-search.scn.
#declare Shared = 42;
#local Private = 1;
#debug concat("inside: Private=", str(Private, 0, 0), "\n")
