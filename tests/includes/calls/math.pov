// Calls of every math.inc macro.
#declare Probe_A = array[7] { 3, -1.5, 4.25, 0, 9, 2, 2.5 }
Probe_V("Mean", Mean(Probe_A))
Probe_V("Std_Dev", Std_Dev(Probe_A, Mean(Probe_A)))
GetStats(Probe_A)
#for (I, 0, 4) Probe_V(concat("StatisticsArray ", str(I, 0, 0)), StatisticsArray[I]) #end
#declare N = 7; // POV-Ray's Histogram counts the first N values, N being global
Histogram(Probe_A, 4)
#for (I, 0, 3) Probe_V(concat("HistogramArray ", str(I, 0, 0)), <HistogramArray[I][0], HistogramArray[I][1]>) #end
#for (M, 0, 3)
  #for (T, 0, 4)
    Probe_V(concat("Interpolate ", str(M, 0, 0), " ", str(T, 0, 0)), Interpolate(T * 0.7 + 1, 1, 4, -2, 5, M * 0.8))
  #end
#end
#declare Probe_U = <1.5, -2, 0.25>;
#declare Probe_W = <-0.3, 0.7, 2>;
#declare Probe_C = rgbft <0.2, 0.4, 0.6, 0.1, 0.3>;
Probe_V("VSqr", VSqr(Probe_U))
Probe_V("VPow", VPow(<1.5, 2, 0.25>, 2.5))
Probe_V("VPow5D", VPow5D(Probe_C, 1.7))
Probe_V("VEq", <VEq(Probe_U, Probe_U), VEq(Probe_U, Probe_W), VEq5D(Probe_C, Probe_C), VEq5D(Probe_C, rgbft <0.2, 0.4, 0.6, 0.1, 0>)>)
Probe_V("VZero", <VZero(<0, 0, 0>), VZero(Probe_U), VZero5D(rgbft 0), VZero5D(Probe_C)>)
Probe_V("VLength5D", VLength5D(Probe_C))
Probe_V("VNormalize5D", VNormalize5D(Probe_C))
Probe_V("VDot5D", VDot5D(Probe_C, rgbft <1, 2, 3, 4, 5>))
Probe_V("VCos_Angle", VCos_Angle(Probe_U, Probe_W))
Probe_V("VAngle", <VAngle(Probe_U, Probe_W), VAngle(Probe_U, Probe_U), VAngleD(Probe_U, Probe_W)>)
Probe_V("VRotation", <VRotation(Probe_U, Probe_W, z), VRotation(Probe_U, Probe_W, -z), VRotationD(Probe_U, Probe_W, y), VRotationD(Probe_W, Probe_U, y)>)
Probe_V("VDist", VDist(Probe_U, Probe_W))
#for (I, 0, 6)
  #local V = <mod(I, 3) - 1, I * 0.4 - 1.3, 1 - I * 0.25>;
  Probe_V(concat("VPerp_To_Vector ", str(I, 0, 0)), VPerp_To_Vector(V))
#end
Probe_V("VPerp_To_Vector 0", VPerp_To_Vector(<0, 0, 0>))
Probe_V("VPerp_To_Vector x", VPerp_To_Vector(x))
Probe_V("VPerp_To_Vector y", VPerp_To_Vector(y))
Probe_V("VPerp_To_Vector z", VPerp_To_Vector(<0, 0, 3>))
Probe_V("VPerp_To_Plane", VPerp_To_Plane(Probe_U, Probe_W))
Probe_V("VPerp_Adjust", VPerp_Adjust(Probe_U, Probe_W))
Probe_V("VProject_Plane", VProject_Plane(Probe_U, Probe_W))
Probe_V("VProject_Axis", VProject_Axis(Probe_U, Probe_W))
Probe_V("VMin VMax", <VMin(Probe_U), VMax(Probe_U)>)
Probe_V("VWith_Len", VWith_Len(Probe_U, 3.5))
#declare Probe_F = function { x * x * y + sin(z) * 2 - y * z }
#declare Probe_Fx = function { y * z }
#declare Probe_Fy = function { x * x - z }
#declare Probe_Fz = function { sin(x + y) }
#declare Probe_P0 = <0.3, -0.7, 1.1>;
Probe_V("vGradient", vGradient(Probe_F, Probe_P0))
Probe_V("vCurl", vCurl(Probe_Fx, Probe_Fy, Probe_Fz, Probe_P0))
Probe_V("Divergence", Divergence(Probe_Fx, Probe_Fy, Probe_Fz, Probe_P0))
Probe_V("Gradient_Length", Gradient_Length(Probe_F, Probe_P0))
Probe_V("Gradient_Directional", Gradient_Directional(Probe_F, Probe_P0, <1, 2, -1>))
#declare Probe_G = fn_Gradient(Probe_F)
Probe_Fn(Probe_G, "fn_Gradient")
#declare Probe_GD = fn_Gradient_Directional(Probe_F, <1, 2, -1>)
Probe_Fn(Probe_GD, "fn_Gradient_Directional")
#declare Probe_D = fn_Divergence(Probe_Fx, Probe_Fy, Probe_Fz)
Probe_Fn(Probe_D, "fn_Divergence")
SetGradientAccuracy(-0.01)
Probe_V("SetGradientAccuracy", __Gradient_Fn_Accuracy_)
Probe_V("vGradient 0.01", vGradient(Probe_F, Probe_P0))
