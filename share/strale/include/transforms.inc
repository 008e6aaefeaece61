// Strale's transforms.inc: the same identifiers and values as POV-Ray 3.7's transforms.inc.
// Macros that build transforms (shears, matrices, reorientation, alignment, spline following)
// and that apply them to points.
#ifndef (TRANSFORMS_INC_TEMP)
#declare TRANSFORMS_INC_TEMP = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including transforms.inc\n"
#end
#include "math.inc"

// Shear_Trans(A, B, C): the linear map sending x, y and z to A, B and C.
#macro Shear_Trans(A, B, C)
  transform { matrix <A.x, A.y, A.z, B.x, B.y, B.z, C.x, C.y, C.z, 0, 0, 0> }
#end

// Matrix_Trans(A, B, C, D): as Shear_Trans, followed by a move to D.
#macro Matrix_Trans(A, B, C, D)
  transform { matrix <A.x, A.y, A.z, B.x, B.y, B.z, C.x, C.y, C.z, D.x, D.y, D.z> }
#end

// Axial_Scale_Trans(Axis, Amount): scaling by Amount along one axis only.
#macro Axial_Scale_Trans(Axis, Amt)
  transform {
    transform { Point_At_Trans(Axis) inverse }
    scale <1, Amt, 1>
    Point_At_Trans(Axis)
  }
#end

// Axis_Rotate_Trans(Axis, Angle): rotation by Angle degrees about Axis (as vaxis_rotate).
#macro Axis_Rotate_Trans(Axis, Angle)
  Shear_Trans(vaxis_rotate(x, Axis, Angle), vaxis_rotate(y, Axis, Angle), vaxis_rotate(z, Axis, Angle))
#end

// Rotate_Around_Trans(Rotation, Point): rotate <a, b, c> with Point as the fixed centre.
#macro Rotate_Around_Trans(Rotation, Point)
  transform { translate -Point rotate Rotation translate Point }
#end

// Reorient_Trans(From, To): the rotation turning direction From onto direction To, about
// their common normal (a half turn when they are opposite, nothing when they agree).
#macro Reorient_Trans(Axis1, Axis2)
  #local From = vnormalize(Axis1);
  #local Onto = vnormalize(Axis2);
  #local Normal = vcross(From, Onto);
  #if (vlength(Normal) > 0)
    #local Normal = vnormalize(Normal);
    #local From_Side = vnormalize(vcross(From, Normal));
    #local Onto_Side = vnormalize(vcross(Onto, Normal));
    // into the frame (From, Normal, From_Side), then out of the frame (Onto, Normal, Onto_Side)
    transform {
      matrix <From.x, Normal.x, From_Side.x, From.y, Normal.y, From_Side.y,
              From.z, Normal.z, From_Side.z, 0, 0, 0>
      matrix <Onto.x, Onto.y, Onto.z, Normal.x, Normal.y, Normal.z,
              Onto_Side.x, Onto_Side.y, Onto_Side.z, 0, 0, 0>
    }
  #elseif (vlength(From - Onto) = 0)
    transform { }
  #else
    transform { Axis_Rotate_Trans(VPerp_To_Vector(Onto), 180) }
  #end
#end

// Point_At_Trans(Direction): a rotation taking +y to Direction.
#macro Point_At_Trans(YAxis)
  #local New_Y = vnormalize(YAxis);
  #local New_X = VPerp_To_Vector(New_Y);
  Shear_Trans(New_X, New_Y, vcross(New_X, New_Y))
#end

// Center_Trans(Object, Axes): moves the centre of Object's box to the origin along the axes
// given (x, y, z or sums of them).
#macro Center_Trans(Object, Axis)
  #local Low = min_extent(Object);
  #local High = max_extent(Object);
  transform { translate -Axis * ((High - Low) / 2 + Low) }
#end

// Align_Trans(Object, Sides, Value): moves Object so that its box side(s) named by Sides
// (-x for the low x side, +x for the high one, and so on) lie at coordinate Value.
#macro Align_Trans(Object, Axis, Pt)
  #local Low = min_extent(Object);
  #local High = max_extent(Object);
  transform {
    #if (Axis.x < -0.5) translate x * (Pt - Low.x) #elseif (Axis.x > 0.5) translate x * (Pt - High.x) #end
    #if (Axis.y < -0.5) translate y * (Pt - Low.y) #elseif (Axis.y > 0.5) translate y * (Pt - High.y) #end
    #if (Axis.z < -0.5) translate z * (Pt - Low.z) #elseif (Axis.z > 0.5) translate z * (Pt - High.z) #end
  }
#end

// Spline_Trans(Spline, Time, Sky, Foresight, Banking): places an object on a spline at Time,
// its +z along the path (looking Foresight ahead), its +y towards Sky, and banked into turns
// by an amount proportional to Banking.
#macro Spline_Trans(Spline, Time, Sky, Foresight, Banking)
  #local Here = <0, 0, 0> + Spline(Time);
  #local Ahead = <0, 0, 0> + Spline(Time + Foresight);
  #local Behind = <0, 0, 0> + Spline(Time - Foresight);
  #local Forward = vnormalize(Ahead - Here);
  #local Right = VPerp_To_Plane(Sky, Forward);
  #local Up = VPerp_To_Plane(Forward, Right);
  #local Frame = Matrix_Trans(Right, Up, Forward, Here)
  #local Turn = VRotation(VProject_Plane((Ahead - Here), Sky), VProject_Plane((Here - Behind), Sky), Up);
  #local Bank = degrees(atan2(Turn * Banking, 1));
  transform { rotate Bank * z transform Frame }
#end

// vtransform(Point, Transform) and vinv_transform(Point, Transform): a point moved by a
// transform, or by its inverse.
#macro vtransform(vec, trans)
  #local Mapping = function { transform { trans } }
  #local Result = Mapping(vec.x, vec.y, vec.z);
  (Result)
#end
#macro vinv_transform(vec, trans)
  #local Mapping = function { transform { trans inverse } }
  #local Result = Mapping(vec.x, vec.y, vec.z);
  (Result)
#end

#version TRANSFORMS_INC_TEMP;
#end
