// Calls of every transforms.inc macro, seen through the points they map.
#macro Probe_T(Label, T)
  #local F = function { transform { T } }
  #debug concat(Label, ": ", vstr(3, F(0, 0, 0), ",", 0, 10), " ", vstr(3, F(1, 0, 0), ",", 0, 10), " ",
                vstr(3, F(0, 1, 0), ",", 0, 10), " ", vstr(3, F(0.3, -0.7, 2), ",", 0, 10), "\n")
#end
Probe_T("Shear_Trans", Shear_Trans(<1, 0.2, 0>, <0.1, 1, 0.3>, <0, -0.4, 1>))
Probe_T("Matrix_Trans", Matrix_Trans(<1, 0.2, 0>, <0.1, 1, 0.3>, <0, -0.4, 1>, <2, 3, -1>))
Probe_T("Axial_Scale_Trans", Axial_Scale_Trans(<1, 2, 0.5>, 3))
Probe_T("Axis_Rotate_Trans", Axis_Rotate_Trans(<1, 1, 0.2>, 33))
Probe_T("Rotate_Around_Trans", Rotate_Around_Trans(<10, 20, 30>, <1, -2, 0.5>))
Probe_T("Reorient_Trans", Reorient_Trans(<1, 0.3, 0>, <-0.2, 1, 0.5>))
Probe_T("Reorient_Trans same", Reorient_Trans(<1, 2, 3>, <2, 4, 6>))
Probe_T("Reorient_Trans opposite", Reorient_Trans(<1, 2, 3>, <-1, -2, -3>))
Probe_T("Point_At_Trans", Point_At_Trans(<0.3, 1, -2>))
#declare Probe_Box = box { <-1, 0.5, 2>, <3, 4, 2.5> }
Probe_T("Center_Trans", Center_Trans(Probe_Box, x + z))
Probe_T("Align_Trans", Align_Trans(Probe_Box, <-1, 1, 0>, 0.25))
Probe_T("Align_Trans z", Align_Trans(Probe_Box, <0, 0, 1>, -2))
#declare Probe_Spline = spline { natural_spline -0.25, <0, 0, 0>, 0, <1, 0, 0>, 0.25, <2, 1, 0.5>, 0.5, <2.5, 0.5, 2>, 0.75, <1, 0, 3>, 1, <0, 1, 3>, 1.25, <-1, 1, 2> }
#for (I, 0, 4)
  Probe_T(concat("Spline_Trans ", str(I, 0, 0)), Spline_Trans(Probe_Spline, I * 0.2, y, 0.05, 0.7))
#end
#declare Probe_Tr = transform { rotate <20, 30, 40> scale <1, 2, 3> translate <1, -1, 0.5> }
Probe_V("vtransform", vtransform(<0.3, 0.4, -1>, Probe_Tr))
Probe_V("vinv_transform", vinv_transform(<0.3, 0.4, -1>, Probe_Tr))
