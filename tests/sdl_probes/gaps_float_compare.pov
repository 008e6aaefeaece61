// = compares floats with a tolerance, and int() of a small negative is printed as 0.
#macro P(Name, V) #debug concat(Name, " = ", str(V, 0, -1), "\n") #end
P("1e-10 = 0", (1e-10 = 0))
P("int(-0.5)", (int(-0.5)))
P("1e-6 = 0", (1e-6 = 0))
P("1 != 1 + 1e-12", (1 != 1 + 1e-12))
