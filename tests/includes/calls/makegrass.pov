// Calls of the makegrass.inc macros: blades and patches measured as meshes, a patch also
// written to a file, prairies of copies.
#declare Probe_Blade = mesh { MakeBlade(0, <0.1, 0, 0.2>, 30, 8, 2, 0.2, 0.05, 0.1, <0, 1, 0.3>, <0, 0, 1>, 1.5, 0, 0) }
Probe_Object(Probe_Blade, "MakeBlade", 0)
#declare Probe_Blade2 = mesh { MakeBlade(1, <0, 0, 0>, -70, 6, 1.8, 0.3, 0.1, 0.15, <0.2, 1, 0>, <1, 0, 0.5>, 2, 1, 0) }
Probe_Object(Probe_Blade2, "MakeBlade smooth fold", 0)
#declare Probe_Patch = MakeGrassPatch(3, 4, 60, 5, 1.5, 0.1, 0.03, 1, <0, 1, 0.3>, <0, -1, 1>, 3, 18264, 1, 360, 3, 0.5, 1, 0, "")
Probe_Object(Probe_Patch, "MakeGrassPatch", 0)
#declare Probe_Patch2 = MakeGrassPatch(3, 3, 10, 4, 1.5, 0.1, 0.03, 0, <0, 1, 0>, <0.5, 0, 1>, 1, 77, 0.5, 90, 1, 0, 0, 0, "")
Probe_Object(Probe_Patch2, "MakeGrassPatch flat", 0)
MakeGrassPatch(3, 3, 60, 4, 1.5, 0.1, 0.03, 1, <0, 1, 0.3>, <0, -1, 1>, 3, 5, 1, 360, 3, 0.5, 1, 1, "probe_out_grass1.inc")
MakeGrassPatch(3, 2, 60, 3, 1.5, 0.1, 0.03, 0, <0, 1, 0.3>, <0, 0, 1>, 3, 6, 1, 360, 3, 0.5, 0, 1, "probe_out_grass2.inc")
#declare Probe_Prairie = MakePrairie(1.2, 2, 1, 3, Probe_Patch2, 779, 1, 1, 0)
Probe_Object(Probe_Prairie, "MakePrairie", 0)
