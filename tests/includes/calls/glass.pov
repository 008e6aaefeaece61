// Glass interiors by macro, drawn on two extra spheres.
sphere { <9, -1, -0.6>, 0.45 material { texture { pigment { rgbf <0.7, 0.9, 0.8, 0.9> } } interior { I_Glass_Exp(0.5) } } }
sphere { <10, -1, -0.6>, 0.45 material { texture { pigment { rgbf <0.9, 0.7, 0.8, 0.9> } } interior { I_Glass_Sqr(0.3) } } }
#declare Probe_I_Exp = interior { I_Glass_Exp(2) }
#declare Probe_I_Sqr = interior { I_Glass_Sqr(2) }
