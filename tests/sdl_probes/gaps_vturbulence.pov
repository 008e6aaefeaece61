// vturbulence, the turbulence displacement of POV-Ray's noise.
#macro V(Name, A) #debug concat(Name, " = <", vstr(3, A, ", ", 0, 6), ">\n") #end
V("vturbulence(2, 0.5, 6, <0.3, 0.7, 1.1>)", vturbulence(2, 0.5, 6, <0.3, 0.7, 1.1>))
V("vturbulence(2, 0.5, 1, <1.5, 2.5, -3.5>)", vturbulence(2, 0.5, 1, <1.5, 2.5, -3.5>))
V("vturbulence(3, 0.25, 4, <10.2, 0.1, 5.7>)", vturbulence(3, 0.25, 4, <10.2, 0.1, 5.7>))
