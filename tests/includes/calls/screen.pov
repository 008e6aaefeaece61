// Calls of every screen.inc macro: the camera frame after each setter, and screen objects
// through Probe_Object (the probe's own camera, declared last, is the one used).
#macro Probe_Frame(Label)
  Probe_V(concat(Label, " CamL"), CamL)
  Probe_V(concat(Label, " CamD"), CamD)
  Probe_V(concat(Label, " CamR"), CamR)
  Probe_V(concat(Label, " CamU"), CamU)
  Probe_V(concat(Label, " zoom aspect"), <Camera_Zoom, Camera_Aspect_Ratio>)
#end
Probe_Frame("include")
Set_Camera_Location(<1, 2, -5>) Probe_Frame("Set_Camera_Location")
Set_Camera_Look_At(<0, 0.5, 1>) Probe_Frame("Set_Camera_Look_At")
Set_Camera_Aspect_Ratio(1.5) Probe_Frame("Set_Camera_Aspect_Ratio")
Set_Camera_Aspect(16, 9) Probe_Frame("Set_Camera_Aspect")
Set_Camera_Sky(<0.1, 1, 0>) Probe_Frame("Set_Camera_Sky")
Set_Camera_Zoom(2) Probe_Frame("Set_Camera_Zoom")
Set_Camera_Angle(50) Probe_Frame("Set_Camera_Angle")
Set_Camera(<3, 1, -4>, <0, 0, 0>, 40) Probe_Frame("Set_Camera")
#declare Probe_Thing = box { <-0.1, -0.2, -0.05>, <0.3, 0.1, 0.05> }
Probe_Object(Screen_Object(Probe_Thing, <0.2, 0.8>, 0.01, <1, 1, 0>, 0.5), "Screen_Object", 1)
Probe_Object(Screen_Object(Probe_Thing, <1, 0>, 0.05, <0, 0, 0>, 1), "Screen_Object free", 1)
Probe_Object(Screen_Plane(texture { pigment { rgb 1 } }, 0.9, <0.1, 0.2>, <0.6, 0.9>), "Screen_Plane", 0)
Reset_Camera() Probe_Frame("Reset_Camera")
Update_Camera() Probe_Frame("Update_Camera")
