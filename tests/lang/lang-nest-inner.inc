// Helper for include-nested.
#debug concat("inner sees OuterLocal=", str(OuterLocal, 0, 0), "\n")
#local InnerLocal = 2;
#declare InnerDeclared = InnerLocal * 5;
