// Helper for scope-include-local and include-in-macro.
#local IncLocal = Base + 1;
#declare FromInc = IncLocal * 2;
#debug concat("in include: IncLocal=", str(IncLocal, 0, 0), "\n")
