// Helper for include-nested: includes lang-nest-inner.inc.
#debug "outer start\n"
#local OuterLocal = 1;
#include "lang-nest-inner.inc"
#debug concat("outer sees InnerDeclared=", str(InnerDeclared, 0, 0), "\n")
#ifndef (InnerLocal) #debug "outer: InnerLocal is gone\n" #end
