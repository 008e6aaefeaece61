// Clock values of a still image (no animation).
#macro P(Name, V) #debug concat(Name, " = ", str(V, 0, 6), "\n") #end
P("clock_delta", clock_delta)
P("initial_clock", initial_clock)
P("final_clock", final_clock)
