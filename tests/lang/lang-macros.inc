// Helper for include-macros: a file of macros.
#macro Twice(A) (2 * A) #end
#macro Say(S) #debug concat(S, "\n") #end
