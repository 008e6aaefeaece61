// Calls of every shapes.inc macro: objects through Probe_Object, values through Probe_V,
// height fields also written to probe_out files.
#declare Probe_Target = sphere { <0.2, 0.1, 0>, 1 }
#declare Probe_Hit = <9, 9, 9>;
#declare Probe_N = <9, 9, 9>;
Probe_V("Isect", <Isect(<0, 0, -5>, z, Probe_Target, Probe_Hit), Isect(<0, 5, -5>, z, Probe_Target, Probe_Hit)>)
Probe_V("Isect hit", Probe_Hit)
Probe_V("IsectN", <IsectN(<0.3, 0.4, -5>, z, Probe_Target, Probe_Hit, Probe_N), IsectN(<3, 0, -5>, z, Probe_Target, Probe_Hit, Probe_N)>)
Probe_V("IsectN hit", Probe_Hit)
Probe_V("IsectN normal", Probe_N)
#declare Probe_Lo = 0; #declare Probe_Hi = 0;
Extents(box { <-1, 2, 0>, <3, 4, 1> rotate 20 * y }, Probe_Lo, Probe_Hi)
Probe_V("Extents min", Probe_Lo)
Probe_V("Extents max", Probe_Hi)
#declare Probe_Box = box { <-1, 0.5, 2>, <1.5, 1.2, 2.5> }
Probe_Object(Center_Object(Probe_Box, x + y + z), "Center_Object", 1)
Probe_Object(Align_Object(Probe_Box, <1, -1, 0>, 0.5), "Align_Object", 1)
#declare Probe_Font = "cyrvetic.ttf";
Probe_Object(object { Bevelled_Text(Probe_Font, "Ab", 6, 35, 0.05, 0.3, 0, no) scale 0.8 translate -x }, "Bevelled_Text", 1)
Probe_Object(object { Bevelled_Text(Probe_Font, "W", 4, 40, 0.1, 0.4, 0.02, yes) }, "Bevelled_Text merge", 1)
Probe_V("Text_Space", <Text_Space(Probe_Font, " a b ", 1.5, 0), Text_Space(Probe_Font, "POV", 1, 0.1)>)
Probe_V("Text_Width", <Text_Width(Probe_Font, " a b ", 1.5, 0), Text_Width(Probe_Font, "POV", 1, 0.1)>)
Probe_V("Align constants", <Align_Left, Align_Right, Align_Center>)
#for (J, 1, 3)
  Probe_Object(object { Circle_Text(Probe_Font, "Strale", 0.4, 0.02, 0.1, 1.2, 0, J, 30) }, concat("Circle_Text ", str(J, 0, 0)), 1)
  Probe_Object(object { Circle_Text(Probe_Font, "Strale", 0.4, 0.02, 0.1, 1.2, 1, J, 30) }, concat("Circle_Text inverted ", str(J, 0, 0)), 1)
#end
Probe_Object(Circle_Text_Valigned(Probe_Font, "Ring", 0.5, 0, 0.2, 1, 0, Align_Center, 90, -90), "Circle_Text_Valigned", 1)
#for (I, 0, 5)
  Probe_Object(Wedge(I * 80 - 20), concat("Wedge ", str(I * 80 - 20, 0, 0)), 1)
#end
Probe_Object(Wedge(180), "Wedge 180", 1)
Probe_Object(Spheroid(<0.1, 0.2, 0.3>, <1.5, 0.5, 1>), "Spheroid", 1)
Probe_Object(Supertorus(1.2, 0.4, 0.5, 2, 0.001, 5), "Supertorus", 1)
Probe_Object(Supertorus(1.0, 0.5, 1.5, 0.5, 0.001, 0), "Supertorus evaluate", 1)
Probe_Object(Supercone(<0, -1, 0>, 1, 0.5, <0.5, 1.5, 0.5>, 0.3, 0.8), "Supercone", 1)
Probe_Object(Supercone(<0, 0, 1>, 1, 0.5, <0, 0, -1>, 0.3, 0.8), "Supercone -z", 1)
Probe_Object(Connect_Spheres(<-1, 0, 0>, 0.8, <1, 0.5, 0.2>, 0.3), "Connect_Spheres", 1)
Probe_Object(Wire_Box(<-1, -0.5, -1.5>, <1.5, 1, 1>, 0.1, no), "Wire_Box", 1)
Probe_Object(Wire_Box_Union(<1, 1, 1>, <-1, -1, -0.9>, 0.1), "Wire_Box_Union flat", 1)
Probe_Object(Wire_Box_Merge(<-1, -0.5, -1.5>, <1.5, 1, 1>, 0.2), "Wire_Box_Merge", 1)
Probe_Object(Round_Box(<-1, -0.5, -1.5>, <1.5, 1, 1>, 0.3, no), "Round_Box", 1)
Probe_Object(Round_Box_Union(<-1, -0.5, -1.5>, <1.5, 1, -1.3>, 0.3), "Round_Box_Union thin", 1)
Probe_Object(Round_Box_Merge(<-1, -0.5, -1.5>, <1.5, 1, 1>, 0.25), "Round_Box_Merge", 1)
Probe_Object(Round_Cylinder(<-1, -1, 0>, <1, 1, 0.5>, 0.7, 0.2, no), "Round_Cylinder", 1)
Probe_Object(Round_Cylinder_Union(<-1, -1, 0>, <1, 1, 0.5>, 0.2, 0.3), "Round_Cylinder_Union thin", 1)
Probe_Object(Round_Cylinder_Merge(<0, -1.5, 0>, <0, 1.5, 0>, 1, 0.4), "Round_Cylinder_Merge", 1)
Probe_Object(Round_Cone(<-1, -1, 0>, 1, <1, 1, 0.5>, 0.5, 0.2, no), "Round_Cone", 1)
Probe_Object(Round_Cone_Union(<-1, -1, 0>, 0.4, <1, 1, 0.5>, 0.9, 0.1), "Round_Cone_Union", 1)
Probe_Object(Round_Cone_Merge(<0, -1.5, 0>, 1, <0, 1.5, 0>, 0.6, 0.2), "Round_Cone_Merge", 1)
Probe_Object(Round_Cone2(<-1, 0, 0>, 0.8, <1, 0.5, 0.2>, 0.3, no), "Round_Cone2", 1)
Probe_Object(Round_Cone2_Union(<-1, 0, 0>, 0.3, <1, 0.5, 0.2>, 0.6), "Round_Cone2_Union", 1)
Probe_Object(Round_Cone2_Merge(<-1, 0, 0>, 0.8, <1, 0.5, 0.2>, 0.3), "Round_Cone2_Merge", 1)
Probe_Object(Round_Cone3(<-1, 0, 0>, 0.8, <1, 0.5, 0.2>, 0.3, no), "Round_Cone3", 1)
Probe_Object(Round_Cone3_Union(<-1, 0, 0>, 0.3, <1, 0.5, 0.2>, 0.6), "Round_Cone3_Union", 1)
Probe_Object(Round_Cone3_Merge(<-1, 0, 0>, 0.8, <1, 0.5, 0.2>, 0.3), "Round_Cone3_Merge", 1)
Probe_Object(mesh { Quad(<-1, -1, 0>, <1, -1, 0.2>, <1, 1, 0>, <-1, 1, -0.3>) }, "Quad", 0)
Probe_Object(mesh { Smooth_Quad(<-1, -1, 0>, -z, <1, -1, 0.2>, <0.1, 0, -1>, <1, 1, 0>, <0, 0.2, -1>, <-1, 1, -0.3>, -z) }, "Smooth_Quad", 0)
#declare Probe_HFn = function { 0.2 * sin(x * 7) * cos(z * 5) + 0.1 * y }
#declare Probe_UVFn = function { 0.3 * x * (1 - y) }
Probe_Object(HF_Square(Probe_HFn, 0, 0, 9, 0, "", <-1.5, 0, -1>, <1.5, 1, 1>), "HF_Square", 0)
Probe_Object(HF_Square(Probe_UVFn, 1, 1, <7, 5>, 1, "", <-1.5, 0, -1>, <1.5, 1, 1>), "HF_Square smooth uv", 0)
Probe_Object(HF_Sphere(Probe_HFn, 0, 1, 10, 1, "", <0.1, 0, 0>, 1.2, 0.5), "HF_Sphere", 0)
Probe_Object(HF_Cylinder(Probe_UVFn, 1, 0, <12, 6>, 1, "", <0, -1, 0>, <0.2, 1, 0.3>, 0.8, 0.4), "HF_Cylinder", 0)
Probe_Object(HF_Torus(Probe_HFn, 0, 0, 12, 0, "", 1.2, 0.4, 0.3), "HF_Torus", 0)
HF_Square(Probe_UVFn, 1, 1, <5, 4>, 1, "probe_out_square.inc", <-1.5, 0, -1>, <1.5, 1, 1>)
HF_Torus(Probe_HFn, 0, 0, 6, 0, "probe_out_torus.inc", 1.2, 0.4, 0.3)
#declare Probe_From_File = object { #include "probe_out_square.inc" }
Probe_Object(Probe_From_File, "HF_Square file", 0)
// HFCreate_ is called by every HF_ macro above
#declare Probe_HFCreate_called = 1; // HFCreate_(
