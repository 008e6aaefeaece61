// Strale's shapes.inc: the same identifiers and values as POV-Ray 3.7's shapes.inc.
// Shape macros: ray tests, centring and alignment, bevelled and circular text, wedges,
// supertorus and supercone, rounded boxes, cylinders and cones, wire boxes, quads, and
// height fields wrapped on squares, spheres, cylinders and tori (as mesh2).
#ifndef (Shapes_Inc_Temp)
#declare Shapes_Inc_Temp = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including shapes.inc\n"
#end
#include "shapes_old.inc"
#include "consts.inc"
#include "transforms.inc"
#include "strings.inc"
#include "math.inc"

// ---- Ray tests and placement.

// Isect(Start, Direction, Object, Hit): whether the ray hits Object; if so Hit is set to the
// first intersection. IsectN also gives the surface normal there.
#macro Isect(Pt, Dir, Obj, OPt)
  #local Normal = <0, 0, 0>;
  #local Found = trace(Obj, Pt, Dir, Normal);
  #local Hit_Something = (vlength(Normal) > 0);
  #if (Hit_Something) #declare OPt = Found; #end
  (Hit_Something)
#end
#macro IsectN(Pt, Dir, Obj, OPt, ONorm)
  #local Normal = <0, 0, 0>;
  #local Found = trace(Obj, Pt, Dir, Normal);
  #local Hit_Something = (vlength(Normal) > 0);
  #if (Hit_Something)
    #declare OPt = Found;
    #declare ONorm = Normal;
  #end
  (Hit_Something)
#end

// Extents(Object, Min, Max): the corners of Object's bounding box.
#macro Extents(Obj, Min, Max)
  #declare Min = min_extent(Obj);
  #declare Max = max_extent(Obj);
#end

// Center_Object and Align_Object: the object moved by Center_Trans / Align_Trans.
#macro Center_Object(Object, Axis) object { Object Center_Trans(Object, Axis) } #end
#macro Align_Object(Object, Axis, Pt) object { Object Align_Trans(Object, Axis, Pt) } #end

// ---- Text.

// Bevelled_Text(Font, Text, Cuts, BevelAngle, BevelDepth, Depth, Offset, UseMerge): text with
// a bevelled front face, made by intersecting Cuts sheared copies of a thin text.
#macro Bevelled_Text(Font, String, Cuts, BevelAng, BevelDepth, Depth, Offset, UseMerge)
  #local Cos_Bevel = cos(radians(BevelAng));
  #local Sin_Bevel = sin(radians(BevelAng));
  #if (UseMerge) merge { #else union { #end
    text { ttf Font, String Depth - BevelDepth, Offset * (x + y) }
    intersection {
      #for (Cut, 0, Cuts - 1)
        #local Turn = 2 * pi * Cut / (Cuts);
        text {
          ttf Font, String BevelDepth, Offset * (x + y)
          translate -z * (BevelDepth + Cut * 0.0001)
          Shear_Trans(x, y, <cos(Turn) * Sin_Bevel, sin(Turn) * Sin_Bevel, Cos_Bevel> / Cos_Bevel)
        }
      #end
    }
    translate z * BevelDepth
  }
#end

// Justification constants for Circle_Text.
#declare Align_Left = 1;
#declare Align_Right = 2;
#declare Align_Center = 3;

// Text_Space(Font, Text, Size, Spacing): the advance width of the text, spaces included
// (measured between two bars so that leading and trailing spaces count).
#macro Text_Space(Font, String, Size, Spacing)
  #local Barred = text { ttf Font concat("|", String, "|") 1 Spacing * x scale <Size, Size, 1> }
  #local Bars = text { ttf Font "||" 1 Spacing * x scale <Size, Size, 1> }
  ((max_extent(Barred).x - min_extent(Barred).x) - (max_extent(Bars).x - min_extent(Bars).x))
#end

// Text_Width(Font, Text, Size, Spacing): the width of the text's ink.
#macro Text_Width(Font, String, Size, Spacing)
  #local Shape = text { ttf Font String 1 Spacing * x scale <Size, Size, 1> }
  (max_extent(Shape).x - min_extent(Shape).x)
#end

// Circle_Text(Font, Text, Size, Spacing, Thickness, Radius, Inverted, Justification, Angle):
// text set along a circle of Radius in the x-y plane, starting at Angle degrees; Inverted
// turns the letter tops towards the centre. Use it inside object { }.
#macro Circle_Text(F, T, S, Sp, Th, R, I, J, A)
  object { Circle_Text_Valigned(F, T, S, Sp, Th, R, I, J, A, 0) }
#end

// Circle_Text_Valigned: as Circle_Text, each letter also turned by Valign degrees about x
// (-90 stands the letters up on an x-z circle).
#macro Circle_Text_Valigned(F, T, S, Sp, Th, R, I, J, A, Valign)
  #local Full_Width = Text_Width(F, T, S, Sp);
  #local Whole_Text = text { ttf F T 1 0 scale <S, S, 1> }
  #local Letter_Height = max_extent(Whole_Text).y;
  #local Letters = array[strlen(T)]
  #if (Full_Width > 2 * pi * R)
    #error concat("\n\n**** Text string \"", T, "\" is too long for a circle of the specified radius.\n\n\n")
  #end
  // the arc the text covers, in degrees (negative: clockwise), and where it starts and ends
  #local Arc = -Full_Width * 180 / pi / R;
  #local Start = A;
  #local Finish = A + Arc;
  #if (((J = Align_Right) & !I) | ((J = Align_Left) & I))
    #local Start = A - Arc;
    #local Finish = A;
  #elseif (J = Align_Center)
    #local Start = A - Arc / 2;
    #local Finish = A + Arc / 2;
  #end
  #for (Index, 1, strlen(T))
    #local Own_Width = Text_Width(F, substr(T, Index, 1), S, Sp);
    #local Before = Text_Width(F, substr(T, 1, Index), S, Sp) - Own_Width;
    #local Letter_Angle = Start + Arc * Before / Full_Width + Own_Width / 2 / Full_Width * Arc;
    #if (I) #local Letter_Angle = Finish - (Letter_Angle - Start); #end
    #local Glyph = text { ttf F substr(T, Index, 1) Th 0 scale <S, S, 1> rotate x * Valign }
    #if (I)
      #local Letters[Index - 1] = object {
        Glyph rotate 180 * z translate <Own_Width / 2, Letter_Height, 0>
        rotate -90 * z translate R * x rotate Letter_Angle * z
      }
    #else
      #local Letters[Index - 1] = object {
        Glyph translate -Own_Width / 2 * x rotate -90 * z translate R * x rotate Letter_Angle * z
      }
    #end
  #end
  union {
    #for (Index, 0, strlen(T) - 1) object { Letters[Index] } #end
  }
#end

// ---- Solids.

// Wedge(Angle): the infinite wedge between the +z half plane (x = 0, z > 0) and that half
// plane turned Angle degrees about y (Angle clamped to 0..360).
#macro Wedge(Angle)
  #local Opening = clamp(Angle, 0, 360);
  #if (Opening < 180)
    difference { plane { -x, 0 } plane { -x, 0 rotate y * Opening } }
  #elseif (Opening = 180)
    plane { -x, 0 }
  #else
    intersection { plane { x, 0 } plane { -x, 0 rotate y * Opening } inverse }
  #end
#end

// Spheroid(Centre, Radii): a sphere scaled by the vector of radii.
#macro Spheroid(Center, Radius) sphere { 0, 1 scale Radius translate Center } #end

// Supertorus(Major, Minor, MajorControl, MinorControl, Accuracy, MaxGradient): a torus whose
// cross sections are superellipses, as an isosurface (MaxGradient < 1 lets POV-Ray estimate).
#macro Supertorus(RMj, RMn, MajorControl, MinorControl, Accuracy, MaxGradient)
  #local Cross_Power = 2 / MinorControl;
  #local Ring_Power = 2 / MajorControl;
  isosurface {
    function {
      pow(pow(abs(pow(pow(abs(x), Ring_Power) + pow(abs(z), Ring_Power), 1 / Ring_Power) - RMj), Cross_Power)
          + pow(abs(y), Cross_Power), 1 / Cross_Power) - RMn
    }
    threshold 0
    contained_by { box { <-RMj - RMn, -RMn, -RMj - RMn>, <RMj + RMn, RMn, RMj + RMn> } }
    #if (MaxGradient >= 1) max_gradient MaxGradient #else evaluate 1, 10, 0.1 #end
    accuracy Accuracy
  }
#end

// Supercone(EndA, A, B, EndB, C, D): a cone with elliptical ends, semi-axes A, B at EndA and
// C, D at EndB: the quartic (x/(A + (C-A)z))^2 + (y/(B + (D-B)z))^2 = 1 cut to 0 <= z <= 1,
// then stretched and turned from z onto EndA-EndB.
#macro Supercone(PtA, A, B, PtB, C, D)
  // with a(z) = A + (C - A) z and b(z) = B + (D - B) z the surface is
  // x^2 b(z)^2 + y^2 a(z)^2 - a(z)^2 b(z)^2 = 0; the terms below are its coefficients
  #local Bq2 = B * B - 2 * B * D + D * D;
  #local Bq1 = 2 * (B * D - B * B);
  #local Aq2 = A * A - 2 * A * C + C * C;
  #local Aq1 = 2 * (A * C - A * A);
  intersection {
    quartic {
      <0, 0, 0, 0, 0, 0, 0, Bq2, Bq1, B * B,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, Aq2, Aq1, A * A, 0, 0, 0, 0,
       -Aq2 * Bq2,
       -(2 * ((B * D - B * B) * Aq2 + (A * C - A * A) * Bq2)),
       -(B * B * Aq2 + 4 * (A * C - A * A) * (B * D - B * B) + A * A * Bq2),
       -(2 * (B * B * (A * C - A * A) + A * A * (B * D - B * B))), -A * A * B * B>
      sturm
    }
    cylinder { 0, z, max(max(abs(A), abs(B)), max(abs(C), abs(D))) }
    bounded_by { cone { 0, max(abs(A), abs(B)), z, max(abs(C), abs(D)) } }
    scale <1, 1, vlength(PtB - PtA)>
    #local Toward = vnormalize(PtB - PtA);
    #if (vlength(Toward - <0, 0, -1>) = 0) scale <1, 1, -1> #else Reorient_Trans(z, Toward) #end
    translate PtA
  }
#end

// Connect_Spheres(CentreA, RadiusA, CentreB, RadiusB): the cone tangent to both spheres
// (the spheres themselves not included).
#macro Connect_Spheres(PtA, RadiusA, PtB, RadiusB)
  #local Axis = PtB - PtA;
  #local Radius_Step = RadiusA - RadiusB;
  #local Length = VDist(PtA, PtB);
  #local Tangent = sqrt(f_sqr(Length) - f_sqr(Radius_Step));
  cone {
    PtA + Axis / Length * Radius_Step * RadiusA / Length, RadiusA * Tangent / Length,
    PtB + Axis / Length * Radius_Step * RadiusB / Length, RadiusB * Tangent / Length
  }
#end

// ---- Boxes built from spheres, cylinders and boxes.

// Shapes_Inset_Box: the box from corner A to corner B shrunk by Radius on every side, or to its
// middle along an axis shorter than 2 Radius (with a warning naming the macro). Leaves the
// corners in Shapes_Inset_Lo and Shapes_Inset_Hi.
#macro Shapes_Inset_Box(A, B, Radius, Who)
  #local Lo = <min(A.x, B.x), min(A.y, B.y), min(A.z, B.z)>;
  #local Hi = <max(A.x, B.x), max(A.y, B.y), max(A.z, B.z)>;
  #local Axes = array[3] { x, y, z }
  #local Names = array[3] { "x", "y", "z" }
  #for (Axis_Index, 0, 2)
    #local Along = Axes[Axis_Index];
    #local Half = abs(vdot(Hi - Lo, Along)) / 2;
    #if (Half < Radius)
      #warning concat("\n", Who, "() macro called with ", Names[Axis_Index], "-size < Radius,\nresults may not be as expected\n")
      #local Step = Half;
    #else
      #local Step = Radius;
    #end
    #local Lo = Lo + Along * Step;
    #local Hi = Hi - Along * Step;
  #end
  #declare Shapes_Inset_Lo = Lo;
  #declare Shapes_Inset_Hi = Hi;
#end

// Shapes_Box_Frame: spheres at the corners and cylinders along the edges of the box Lo..Hi,
// skipping the duplicates of a flat box.
#macro Shapes_Box_Frame(Lo, Hi, R)
  #local Wide = (Lo.x != Hi.x);
  #local Tall = (Lo.y != Hi.y);
  #local Deep = (Lo.z != Hi.z);
  #local C000 = Lo;
  #local C100 = <Hi.x, Lo.y, Lo.z>;
  #local C101 = <Hi.x, Lo.y, Hi.z>;
  #local C001 = <Lo.x, Lo.y, Hi.z>;
  #local C010 = <Lo.x, Hi.y, Lo.z>;
  #local C110 = <Hi.x, Hi.y, Lo.z>;
  #local C111 = Hi;
  #local C011 = <Lo.x, Hi.y, Hi.z>;
  sphere { C000, R }
  #if (Wide) sphere { C100, R } #end
  #if (Wide & Deep) sphere { C101, R } #end
  #if (Deep) sphere { C001, R } #end
  #if (Tall) sphere { C010, R } #end
  #if (Wide & Tall) sphere { C110, R } #end
  #if (Wide & Tall & Deep) sphere { C111, R } #end
  #if (Tall & Deep) sphere { C011, R } #end
  #if (Wide)
    cylinder { C000, C100, R } cylinder { C001, C101, R }
    cylinder { C011, C111, R } cylinder { C010, C110, R }
  #end
  #if (Tall)
    cylinder { C000, C010, R } cylinder { C100, C110, R }
    cylinder { C101, C111, R } cylinder { C001, C011, R }
  #end
  #if (Deep)
    cylinder { C011, C010, R } cylinder { C001, C000, R }
    cylinder { C111, C110, R } cylinder { C101, C100, R }
  #end
#end

// Wire_Box(A, B, WireRadius, UseMerge): the edges of the box A..B as wires, inside the box.
#macro Wire_Box(A, B, WireRadius, UseMerge)
  Shapes_Inset_Box(A, B, WireRadius, "Wire_Box")
  #local Lo = Shapes_Inset_Lo;
  #local Hi = Shapes_Inset_Hi;
  #if (UseMerge) merge { #else union { #end
    Shapes_Box_Frame(Lo, Hi, WireRadius)
  }
#end
#macro Wire_Box_Union(A, B, WireRadius) Wire_Box(A, B, WireRadius, no) #end
#macro Wire_Box_Merge(A, B, WireRadius) Wire_Box(A, B, WireRadius, yes) #end

// Round_Box(A, B, EdgeRadius, UseMerge): the box A..B with edges rounded by EdgeRadius.
#macro Round_Box(A, B, EdgeRadius, UseMerge)
  Shapes_Inset_Box(A, B, EdgeRadius, "Round_Box")
  #local Lo = Shapes_Inset_Lo;
  #local Hi = Shapes_Inset_Hi;
  #if (UseMerge) merge { #else union { #end
    Shapes_Box_Frame(Lo, Hi, EdgeRadius)
    box { Lo - EdgeRadius * x, Hi + EdgeRadius * x }
    box { Lo - EdgeRadius * y, Hi + EdgeRadius * y }
    box { Lo - EdgeRadius * z, Hi + EdgeRadius * z }
  }
#end
#macro Round_Box_Union(A, B, EdgeRadius) Round_Box(A, B, EdgeRadius, no) #end
#macro Round_Box_Merge(A, B, EdgeRadius) Round_Box(A, B, EdgeRadius, yes) #end

// Round_Cylinder(A, B, Radius, EdgeRadius, UseMerge): a cylinder with rounded rims.
#macro Round_Cylinder(A, B, Radius, EdgeRadius, UseMerge)
  #if (UseMerge) merge { #else union { #end
    #if (Radius < EdgeRadius)
      #warning "\nRound_Cylinder() macro called with Radius < EdgeRadius,\nresults may not be as expected\n"
      #local End_A = A + vnormalize(B - A) * Radius;
      #local End_B = B + vnormalize(A - B) * Radius;
      cylinder { End_A, End_B, Radius }
      sphere { 0, Radius translate End_A }
      sphere { 0, Radius translate End_B }
    #else
      #local End_A = A + vnormalize(B - A) * EdgeRadius;
      #local End_B = B + vnormalize(A - B) * EdgeRadius;
      cylinder { A, B, Radius - EdgeRadius }
      cylinder { End_A, End_B, Radius }
      torus { Radius - EdgeRadius, EdgeRadius translate y * EdgeRadius Point_At_Trans(B - A) translate A }
      torus {
        Radius - EdgeRadius, EdgeRadius translate y * (vlength(A - B) - EdgeRadius)
        Point_At_Trans(B - A) translate A
      }
    #end
  }
#end
#macro Round_Cylinder_Union(A, B, Radius, EdgeRadius) Round_Cylinder(A, B, Radius, EdgeRadius, no) #end
#macro Round_Cylinder_Merge(A, B, Radius, EdgeRadius) Round_Cylinder(A, B, Radius, EdgeRadius, yes) #end

// Round_Cone(EndA, RadiusA, EndB, RadiusB, EdgeRadius, UseMerge): a cone with rounded rims.
#macro Round_Cone(PtA, RadiusA, PtB, RadiusB, EdgeRadius, UseMerge)
  #if (min(RadiusA, RadiusB) < EdgeRadius)
    #warning "\nRound_Cone() macro called with Radius < EdgeRadius,\nresults may not be as expected\n"
  #end
  // work from the narrow end (Small) to the wide end (Large)
  #local Swap = (RadiusA > RadiusB);
  #local R_Small = (Swap ? RadiusB : RadiusA);
  #local R_Large = (Swap ? RadiusA : RadiusB);
  #local P_Small = (Swap ? PtB : PtA);
  #local P_Large = (Swap ? PtA : PtB);
  #local Axis = vnormalize(P_Large - P_Small);
  #local Slope = atan2(R_Large - R_Small, VDist(P_Small, P_Large));
  #if (UseMerge) merge { #else union { #end
    #local Ring_Small = R_Small - EdgeRadius * tan(pi / 4 - Slope / 2);
    #local Ring_Large = R_Large - EdgeRadius / tan(pi / 4 - Slope / 2);
    torus { Ring_Small, EdgeRadius Point_At_Trans(Axis) translate P_Small + Axis * EdgeRadius }
    torus { Ring_Large, EdgeRadius Point_At_Trans(Axis) translate P_Large - Axis * EdgeRadius }
    cone {
      P_Small + Axis * (EdgeRadius - EdgeRadius * sin(Slope)), Ring_Small + EdgeRadius * cos(Slope),
      P_Large - Axis * (EdgeRadius + EdgeRadius * sin(Slope)), Ring_Large + EdgeRadius * cos(Slope)
    }
    cone { P_Small, Ring_Small, P_Large, Ring_Large }
  }
#end
#macro Round_Cone_Union(PtA, RadiusA, PtB, RadiusB, EdgeRadius) Round_Cone(PtA, RadiusA, PtB, RadiusB, EdgeRadius, no) #end
#macro Round_Cone_Merge(PtA, RadiusA, PtB, RadiusB, EdgeRadius) Round_Cone(PtA, RadiusA, PtB, RadiusB, EdgeRadius, yes) #end

// Round_Cone2(EndA, RadiusA, EndB, RadiusB, UseMerge): two spheres joined by their tangent cone.
#macro Round_Cone2(PtA, RadiusA, PtB, RadiusB, UseMerge)
  #if (f_sqr(VDist(PtA, PtB)) - f_sqr(RadiusA - RadiusB) < 0)
    #error "Round_Cone2() macro called with parameters that can't be handled correctly"
  #end
  #if (UseMerge) merge { #else union { #end
    sphere { PtA, RadiusA }
    sphere { PtB, RadiusB }
    Connect_Spheres(PtA, RadiusA, PtB, RadiusB)
  }
#end
#macro Round_Cone2_Union(PtA, RadiusA, PtB, RadiusB) Round_Cone2(PtA, RadiusA, PtB, RadiusB, no) #end
#macro Round_Cone2_Merge(PtA, RadiusA, PtB, RadiusB) Round_Cone2(PtA, RadiusA, PtB, RadiusB, yes) #end

// Round_Cone3(EndA, RadiusA, EndB, RadiusB, UseMerge): a cone capped by the spheres that
// meet its side tangentially at the end circles.
#macro Round_Cone3(PtA, RadiusA, PtB, RadiusB, UseMerge)
  #local Axis = vnormalize(PtB - PtA);
  #local Slope = atan2(RadiusB - RadiusA, VDist(PtA, PtB));
  #if (UseMerge) merge { #else union { #end
    cone { PtA, RadiusA, PtB, RadiusB }
    sphere { PtA + Axis * tan(Slope) * RadiusA, RadiusA / cos(Slope) }
    sphere { PtB + Axis * tan(Slope) * RadiusB, RadiusB / cos(Slope) }
  }
#end
#macro Round_Cone3_Union(PtA, RadiusA, PtB, RadiusB) Round_Cone3(PtA, RadiusA, PtB, RadiusB, no) #end
#macro Round_Cone3_Merge(PtA, RadiusA, PtB, RadiusB) Round_Cone3(PtA, RadiusA, PtB, RadiusB, yes) #end

// Quad(A, B, C, D) and Smooth_Quad: a quadrilateral as two triangles (for meshes).
#macro Quad(A, B, C, D)
  triangle { A, B, C }
  triangle { A, C, D }
#end
#macro Smooth_Quad(A, NA, B, NB, C, NC, D, ND)
  smooth_triangle { A, NA, B, NB, C, NC }
  smooth_triangle { A, NA, C, NC, D, ND }
#end

// ---- Height fields wrapped on surfaces, built as mesh2 objects (or written to FileName as
// mesh2 text when FileName is not ""). Function gives the height: of (u, v, 0) when
// UseUVheight is 1, else of the surface point. Res is the grid size (a float or <u, v>);
// Smooth 1 adds normals from neighbouring points; UseUVtexture 1 adds uv coordinates.

// Shapes_HF_Grid: the grid of points PArr of one kind of surface (0 square, 1 sphere,
// 2 cylinder, 3 torus); with Smooth the grid has one extra ring of points for the normals.
#macro Shapes_HF_Grid(Kind, Function, UVheight, Smooth, xRes, zRes, P1, P2, P3, P4)
  #local Grid = array[xRes + 1 + Smooth][zRes + 1 + Smooth]
  #if (Kind = 2)
    #local Axis = P2 - P1;
    #local Base = VPerp_To_Vector(Axis);
  #end
  #for (J, 1 - Smooth, xRes + Smooth)
    #for (K, 1 - Smooth, zRes + Smooth)
      #local UV = <(J - 1) / (xRes - 1), 0, (K - 1) / (zRes - 1)>;
      #switch (Kind)
        #case (0) // square from corner P1 to corner P2, heights along y scaled by the box
          #local Ext = P2 - P1;
          #local P = (UV * Ext * <1, 0, 1> + P1);
        #break
        #case (1) // sphere of centre P1 and radius P2, heights along the radius times P3
          #local Dir = vrotate(vrotate(x, (-89.9999 + 179.9998 * UV.z) * z), -360 * UV.x * y);
          #local P = P1 + Dir * P2;
        #break
        #case (2) // cylinder from P1 to P2 of radius P3, heights outwards times P4
          #local Dir = vaxis_rotate(Base, Axis, -360 * UV.x - 90);
          #local P = P1 + Axis * UV.z + Dir * P3;
        #break
        #case (3) // torus of radii P1 and P2, heights outwards times P3
          #local Dir = vrotate(vrotate(-x, 360 * UV.z * z), -360 * UV.x * y);
          #local P = vrotate(P1 * x, -360 * UV.x * y) + Dir * P2;
        #break
      #end
      #local H = (UVheight ? Function(UV.x, UV.z, 0) : Function(P.x, P.y, P.z));
      #switch (Kind)
        #case (0) #local Grid[J][K] = P + H * Ext * y; #break
        #case (1) #case (3) #local Grid[J][K] = P + H * Dir * P3; #break
        #case (2) #local Grid[J][K] = P + H * Dir * P4; #break
      #end
    #end
  #end
  Grid
#end

#macro HF_Square(Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, MnExt, MxExt)
  Shapes_HF(0, Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, MnExt, MxExt, 0, 0)
#end
#macro HF_Sphere(Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, Center, Radius, Depth)
  Shapes_HF(1, Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, Center, Radius, Depth, 0)
#end
#macro HF_Cylinder(Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, EndA, EndB, Radius, Depth)
  Shapes_HF(2, Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, EndA, EndB, Radius, Depth)
#end
#macro HF_Torus(Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, Major, Minor, Depth)
  Shapes_HF(3, Function, UseUVheight, UseUVtexture, Res, Smooth, FileName, Major, Minor, Depth, 0)
#end

// Shapes_HF: sets up the names HFCreate_ reads (WriteFile, xRes, zRes, UVtex, Smooth, PArr,
// FileName) and calls it.
#macro Shapes_HF(Kind, Function, UseUVheight, UseUVtexture, Res, Smooth_In, FileName, P1, P2, P3, P4)
  #local WriteFile = (strlen(FileName) > 0);
  #local xRes = (<1, 1> * Res).x;
  #local zRes = (<1, 1> * Res).y;
  #local UVtex = (UseUVtexture = 1);
  #local Smooth = (Smooth_In = 1);
  #local PArr = Shapes_HF_Grid(Kind, Function, (UseUVheight = 1), Smooth, xRes, zRes, P1, P2, P3, P4)
  HFCreate_()
#end

// HFCreate_(): the mesh2 of the grid PArr[1..xRes][1..zRes] made by the HF_ macros, two
// triangles per grid cell; in the scene or as text in the file FileName.
#macro HFCreate_()
  #local Count = xRes * zRes;
  #if (WriteFile)
    #fopen _HFMACRO_OUTPUT_FILE FileName write
    #write (_HFMACRO_OUTPUT_FILE, "mesh2 {\nvertex_vectors {\n", Count)
    #for (J, 1, xRes) #for (K, 1, zRes) #write (_HFMACRO_OUTPUT_FILE, ",\n", PArr[J][K]) #end #end
    #write (_HFMACRO_OUTPUT_FILE, "\n}\n")
    #if (Smooth)
      #write (_HFMACRO_OUTPUT_FILE, "normal_vectors {\n", Count)
      #for (J, 1, xRes)
        #for (K, 1, zRes)
          #write (_HFMACRO_OUTPUT_FILE, ",\n", vnormalize(vcross(PArr[J][K + 1] - PArr[J][K - 1], PArr[J + 1][K] - PArr[J - 1][K])))
        #end
      #end
      #write (_HFMACRO_OUTPUT_FILE, "\n}\n")
    #end
    #if (UVtex)
      #write (_HFMACRO_OUTPUT_FILE, "uv_vectors {\n", Count)
      #for (J, 1, xRes) #for (K, 1, zRes) #write (_HFMACRO_OUTPUT_FILE, ",\n", <(J - 1) / (xRes - 1), (K - 1) / (zRes - 1)>) #end #end
      #write (_HFMACRO_OUTPUT_FILE, "\n}\n")
    #end
    #write (_HFMACRO_OUTPUT_FILE, "face_indices {\n", (xRes - 1) * (zRes - 1) * 2)
    #for (J, 0, xRes - 2)
      #for (A, J * zRes, J * zRes + zRes - 2)
        #write (_HFMACRO_OUTPUT_FILE, ",\n", <A, A + zRes, A + zRes + 1>, ",\n", <A, A + zRes + 1, A + 1>)
      #end
    #end
    #if (UVtex)
      #write (_HFMACRO_OUTPUT_FILE, "\n}\nuv_mapping\n}")
    #else
      #write (_HFMACRO_OUTPUT_FILE, "\n}\n}")
    #end
    #fclose _HFMACRO_OUTPUT_FILE
  #else
    mesh2 {
      vertex_vectors { Count #for (J, 1, xRes) #for (K, 1, zRes) , PArr[J][K] #end #end }
      #if (Smooth)
        normal_vectors {
          Count
          #for (J, 1, xRes)
            #for (K, 1, zRes)
              , vnormalize(vcross(PArr[J][K + 1] - PArr[J][K - 1], PArr[J + 1][K] - PArr[J - 1][K]))
            #end
          #end
        }
      #end
      #if (UVtex)
        uv_vectors { Count #for (J, 1, xRes) #for (K, 1, zRes) , <(J - 1) / (xRes - 1), (K - 1) / (zRes - 1)> #end #end }
      #end
      face_indices {
        (xRes - 1) * (zRes - 1) * 2
        #for (J, 0, xRes - 2)
          #for (A, J * zRes, J * zRes + zRes - 2) , <A, A + zRes, A + zRes + 1>, <A, A + zRes + 1, A + 1> #end
        #end
      }
      #if (UVtex) uv_mapping #end
    }
  #end
#end

#version Shapes_Inc_Temp;
#end
