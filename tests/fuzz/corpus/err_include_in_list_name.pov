#declare K = bspline_curve { degree 3 closed points#include "colors.inc"
camera  { <1,0,0>, <0,1,0+1,0,0>, <0,1{ ,0