// Strale's math.inc: the same identifiers and values as POV-Ray 3.7's math.inc.
// Mathematical macros and functions: statistics, degree trigonometry, vectors, gradients.
#ifndef (MATH_INC_TEMP)
#declare MATH_INC_TEMP = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including math.inc\n"
#end
#include "functions.inc"

// ---- Statistics over one-dimensional arrays of floats.

// Mean(Values): the arithmetic mean.
#macro Mean(A)
  #local Total = 0;
  #for (Index, 0, dimension_size(A, 1) - 1)
    #local Total = Total + A[Index];
  #end
  (Total / dimension_size(A, 1))
#end

// Std_Dev(Values, Mean): the population standard deviation around a given mean.
#macro Std_Dev(A, M)
  #local Squares = 0;
  #for (Index, 0, dimension_size(A, 1) - 1)
    #local Squares = Squares + pow(A[Index] - M, 2);
  #end
  sqrt(Squares / dimension_size(A, 1))
#end

// GetStats(Values): prints count, mean, minimum, maximum and standard deviation, and leaves
// them in the global StatisticsArray[5] in that order.
#macro GetStats(ValArr)
  #local Count = dimension_size(ValArr, 1);
  #local Total = 0;
  #local Squares = 0;
  #local Lowest = 10e15;
  #local Highest = -10e15;
  #for (Index, 0, Count - 1)
    #local Value = ValArr[Index];
    #local Total = Total + Value;
    #local Squares = Squares + (Value * Value);
    #if (Value > Highest) #local Highest = Value; #end
    #if (Value < Lowest) #local Lowest = Value; #end
  #end
  #local Average = Total / Count;
  #local Deviation = sqrt((Squares / Count) - Average * Average);
  #debug concat("\nN      = ", str(Count, 0, 0), "\n")
  #debug concat("Mean   = ", str(Average, 0, -1), "\n")
  #debug concat("Min    = ", str(Lowest, 0, -1), "\n")
  #debug concat("Max    = ", str(Highest, 0, -1), "\n")
  #debug concat("StdDev = ", str(Deviation, 0, -1), "\n")
  #declare StatisticsArray = array[5] { Count, Average, Lowest, Highest, Deviation }
#end

// Histogram(Values, Intervals): calls GetStats, then counts the values in Intervals equal bins
// between the minimum and maximum. Result in the global HistogramArray[Intervals][2]: the bin
// centre and its count. The maximum itself falls into the last bin. As in POV-Ray's file, the
// values counted are the first N, N being the scene's own identifier when it has one.
#macro Histogram(ValArr, Intervals)
  GetStats(ValArr)
  #local Lowest = StatisticsArray[2];
  #local Highest = StatisticsArray[3];
  #local Bins = int(Intervals);
  #local Width = (Highest - Lowest) / (Bins);
  #local Counts = array[Bins][2]
  #for (Bin, 0, Bins - 1)
    #local Counts[Bin][0] = Lowest + Width * (Bin + 0.5);
    #local Counts[Bin][1] = 0;
  #end
  #ifdef (N) #local Count = N; #else #local Count = dimension_size(ValArr, 1); #end
  #for (Index, 0, Count - 1)
    #local Bin = int((ValArr[Index] - Lowest) / Width);
    #if (Bin >= Bins) #local Bin = Bin - 1; #end
    #local Counts[Bin][1] = Counts[Bin][1] + 1;
  #end
  #declare HistogramArray = Counts
#end

// ---- Float functions: trigonometry in degrees, parity, sign, clipping and range mapping.
// clamp(V, Min, Max) wraps V into [Min, Max); clip(V, Min, Max) limits it;
// adj_range(V, Min, Max) maps [0, 1] onto [Min, Max]; adj_range2 maps [A, B] onto [C, D].
#declare sind = function (x) { sin(radians(x)) }
#declare cosd = function (x) { cos(radians(x)) }
#declare tand = function (x) { tan(radians(x)) }
#declare asind = function (x) { degrees(asin(x)) }
#declare acosd = function (x) { degrees(acos(x)) }
#declare atand = function (x) { degrees(atan(x)) }
#declare atan2d = function (x, y) { degrees(atan2(x, y)) }
#declare max3 = function (x, y, z) { max(x, y, z) }
#declare min3 = function (x, y, z) { min(x, y, z) }
#declare even = function (x) { select(mod(x, 2), 0, 1, 0) }
#declare odd = function (x) { select(mod(x, 2), 1, 0, 1) }
#declare f_sqr = function (x) { (x * x) }
#declare sgn = function (x) { select(x, -1, 0, 1) }
#declare clip = function (x, y, z) { min(z, max(x, y)) }
#declare clamp = function (x, y, z) { mod(x - y, z - y) + select(mod(x - y, z - y), z, y) }
#declare adj_range = function (x, y, z) { x * (z - y) + y }
#declare adj_range2 = function (x, y, z, _Math_INC_OMn, _Math_INC_OMx) {
  ((x - y) / (z - y)) * (_Math_INC_OMx - _Math_INC_OMn) + _Math_INC_OMn
}

// Interpolate(T, T0, T1, V0, V1, Method): the value between V0 and V1 for T between T0 and T1;
// Method 0 eases in and out along a cosine, any other Method is the power of the ramp
// (1 linear, 2 quadratic, ...).
#macro Interpolate(GC, GS, GE, TS, TE, Method)
  // the outer parentheses close after #end, so the macro can stand inside any expression
  (#if (Method != 0)
    (TS + (TE - TS) * pow((GC - GS) / (GE - GS), Method))
  #else
    #local Ease = (1 - cos((GC - GS) / (GE - GS) * pi)) * 0.5;
    (TS * (1 - Ease) + TE * Ease)
  #end)
#end

// ---- Vectors. The 5D forms also use the filter and transmit components of colours.
#macro VSqr(V) (V * V) #end
#macro VPow(V, P) <pow(V.x, P), pow(V.y, P), pow(V.z, P)> #end
#macro VPow5D(V, P) <pow(V.x, P), pow(V.y, P), pow(V.z, P), pow(V.filter, P), pow(V.transmit, P)> #end
#macro VEq(V1, V2) (V1.x = V2.x & V1.y = V2.y & V1.z = V2.z) #end
#macro VEq5D(V1, V2)
  (V1.x = V2.x & V1.y = V2.y & V1.z = V2.z & V1.filter = V2.filter & V1.transmit = V2.transmit)
#end
#macro VZero(V1) (V1.x = 0 & V1.y = 0 & V1.z = 0) #end
#macro VZero5D(V1) (V1.x = 0 & V1.y = 0 & V1.z = 0 & V1.filter = 0 & V1.transmit = 0) #end
#macro VDot5D(V1, V2)
  (V1.x * V2.x + V1.y * V2.y + V1.z * V2.z + V1.filter * V2.filter + V1.transmit * V2.transmit)
#end
#macro VLength5D(V) sqrt(VDot5D(V, V)) #end
#macro VNormalize5D(V) (V / sqrt(VDot5D(V, V))) #end

// Angles between vectors, in radians (VAngle) or degrees (VAngleD); the cosine is clipped to 1
// so that parallel vectors give 0 and not a domain error.
#macro VCos_Angle(V1, V2) vdot(vnormalize(V1), vnormalize(V2)) #end
#macro VAngle(V1, V2) acos(min(1, VCos_Angle(V1, V2))) #end
#macro VAngleD(V1, V2) degrees(acos(min(1, VCos_Angle(V1, V2)))) #end
// Signed angle from V1 to V2, negative when the turn is clockwise seen from Axis.
#macro VRotation(V1, V2, Axis)
  (acos(min(VCos_Angle(V1, V2), 1)) * (vdot(Axis, vcross(V1, V2)) < 0 ? -1 : 1))
#end
#macro VRotationD(V1, V2, Axis)
  (degrees(acos(min(VCos_Angle(V1, V2), 1))) * (vdot(Axis, vcross(V1, V2)) < 0 ? -1 : 1))
#end
#macro VDist(V1, V2) vlength(V1 - V2) #end

// A unit vector perpendicular to V: crossed with the axis V points along least (z first,
// then y, then x), which keeps the cross product well away from zero. <0,0,0> for <0,0,0>.
#macro VPerp_To_Vector(v0)
  #if (vlength(v0) = 0)
    #local Normal = <0, 0, 0>;
  #else
    #local Least = min(abs(v0.x), abs(v0.y), abs(v0.z));
    #local Partner = (abs(v0.z) = Least ? z : (abs(v0.y) = Least ? y : x));
    #local Normal = vnormalize(vcross(v0, Partner));
  #end
  Normal
#end
// The unit normal of the plane through V1 and V2.
#macro VPerp_To_Plane(V1, V2) (vnormalize(vcross(V1, V2))) #end
// V made perpendicular to Axis (unit length, in the plane of V and Axis).
#macro VPerp_Adjust(V, Axis) vnormalize(vcross(vcross(Axis, V), Axis)) #end
// V projected onto the plane whose normal is Axis, and onto Axis itself.
#macro VProject_Plane(V, Axis)
  #local Unit_Axis = vnormalize(Axis);
  (V - vdot(V, Unit_Axis) * Unit_Axis)
#end
#macro VProject_Axis(V, Axis) (Axis * vdot(V, Axis) / vdot(Axis, Axis)) #end
#macro VMin(V) (min3(V.x, V.y, V.z)) #end
#macro VMax(V) (max3(V.x, V.y, V.z)) #end
#macro VWith_Len(V, Len) (Len * vnormalize(V)) #end

// ---- Derivatives of user functions by central differences of step __Gradient_Fn_Accuracy_.
#ifndef (__Gradient_Fn_Accuracy_)
  #declare __Gradient_Fn_Accuracy_ = 0.001;
#end
#macro SetGradientAccuracy(Value)
  #declare __Gradient_Fn_Accuracy_ = abs(Value);
#end

// fn_Gradient(F): a function giving the length of F's gradient.
#macro fn_Gradient(__Gradient_Fn)
  function {
    f_r(__Gradient_Fn(x + __Gradient_Fn_Accuracy_, y, z) - __Gradient_Fn(x - __Gradient_Fn_Accuracy_, y, z),
        __Gradient_Fn(x, y + __Gradient_Fn_Accuracy_, z) - __Gradient_Fn(x, y - __Gradient_Fn_Accuracy_, z),
        __Gradient_Fn(x, y, z + __Gradient_Fn_Accuracy_) - __Gradient_Fn(x, y, z - __Gradient_Fn_Accuracy_))
      / (2 * __Gradient_Fn_Accuracy_)
  }
#end

// fn_Gradient_Directional(F, Direction): a function giving F's derivative along Direction.
#macro fn_Gradient_Directional(__Gradient_Fn, Dir)
  #local Unit_X = vnormalize(Dir).x;
  #local Unit_Y = vnormalize(Dir).y;
  #local Unit_Z = vnormalize(Dir).z;
  function {
    ((__Gradient_Fn(x + __Gradient_Fn_Accuracy_, y, z) - __Gradient_Fn(x - __Gradient_Fn_Accuracy_, y, z)) * Unit_X
     + (__Gradient_Fn(x, y + __Gradient_Fn_Accuracy_, z) - __Gradient_Fn(x, y - __Gradient_Fn_Accuracy_, z)) * Unit_Y
     + (__Gradient_Fn(x, y, z + __Gradient_Fn_Accuracy_) - __Gradient_Fn(x, y, z - __Gradient_Fn_Accuracy_)) * Unit_Z)
      / (2 * __Gradient_Fn_Accuracy_)
  }
#end

// fn_Divergence(Fx, Fy, Fz): a function giving the divergence of the field (Fx, Fy, Fz).
#macro fn_Divergence(__Gradient_Fnx, __Gradient_Fny, __Gradient_Fnz)
  function {
    (__Gradient_Fnx(x + __Gradient_Fn_Accuracy_, y, z) - __Gradient_Fnx(x - __Gradient_Fn_Accuracy_, y, z)
     + __Gradient_Fny(x, y + __Gradient_Fn_Accuracy_, z) - __Gradient_Fny(x, y - __Gradient_Fn_Accuracy_, z)
     + __Gradient_Fnz(x, y, z + __Gradient_Fn_Accuracy_) - __Gradient_Fnz(x, y, z - __Gradient_Fn_Accuracy_))
      / (2 * __Gradient_Fn_Accuracy_)
  }
#end

// vGradient(F, Point): F's gradient vector at a point.
#macro vGradient(__Gradient_Fn, p0)
  #local H = __Gradient_Fn_Accuracy_;
  #local Px = p0.x;
  #local Py = p0.y;
  #local Pz = p0.z;
  (<__Gradient_Fn(Px + H, Py, Pz) - __Gradient_Fn(Px - H, Py, Pz),
    __Gradient_Fn(Px, Py + H, Pz) - __Gradient_Fn(Px, Py - H, Pz),
    __Gradient_Fn(Px, Py, Pz + H) - __Gradient_Fn(Px, Py, Pz - H)> / (2 * H))
#end

// vCurl(Fx, Fy, Fz, Point): the curl of the field (Fx, Fy, Fz) at a point.
#macro vCurl(__Gradient_Fnx, __Gradient_Fny, __Gradient_Fnz, p0)
  #local H = __Gradient_Fn_Accuracy_;
  #local Px = p0.x;
  #local Py = p0.y;
  #local Pz = p0.z;
  (<__Gradient_Fnz(Px, Py + H, Pz) - __Gradient_Fnz(Px, Py - H, Pz)
      - __Gradient_Fny(Px, Py, Pz + H) + __Gradient_Fny(Px, Py, Pz - H),
    __Gradient_Fnx(Px, Py, Pz + H) - __Gradient_Fnx(Px, Py, Pz - H)
      - __Gradient_Fnz(Px + H, Py, Pz) + __Gradient_Fnz(Px - H, Py, Pz),
    __Gradient_Fny(Px + H, Py, Pz) - __Gradient_Fny(Px - H, Py, Pz)
      - __Gradient_Fnx(Px, Py + H, Pz) + __Gradient_Fnx(Px, Py - H, Pz)> / (2 * H))
#end

// Divergence(Fx, Fy, Fz, Point): the divergence of the field at a point.
#macro Divergence(__Gradient_Fnx, __Gradient_Fny, __Gradient_Fnz, p0)
  #local H = __Gradient_Fn_Accuracy_;
  #local Px = p0.x;
  #local Py = p0.y;
  #local Pz = p0.z;
  ((__Gradient_Fnx(Px + H, Py, Pz) - __Gradient_Fnx(Px - H, Py, Pz)
    + __Gradient_Fny(Px, Py + H, Pz) - __Gradient_Fny(Px, Py - H, Pz)
    + __Gradient_Fnz(Px, Py, Pz + H) - __Gradient_Fnz(Px, Py, Pz - H)) / (2 * H))
#end

// Gradient_Length(F, Point) and Gradient_Directional(F, Point, Direction) at a point.
#macro Gradient_Length(__Gradient_Fn, p0)
  vlength(vGradient(function { __Gradient_Fn(x, y, z) }, p0))
#end
#macro Gradient_Directional(__Gradient_Fn, p0, Dir)
  vdot(vGradient(function { __Gradient_Fn(x, y, z) }, p0), vnormalize(Dir))
#end

#version MATH_INC_TEMP;
#end
