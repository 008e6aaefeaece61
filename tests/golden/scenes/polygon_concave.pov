// A concave polygon and a polygon with a hole (two loops), seen at an angle.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <2, 5, -6> White }
background { White * 0.9 }
polygon { 7, <-2.5, 0>, <-0.5, 0>, <-0.5, 2>, <-1.5, 0.8>, <-2.5, 2>, <-2.5, 0>, <-2.5, 0>
  pigment { Red } }
polygon { 10,
  <0.3, 0>, <2.5, 0>, <2.5, 2>, <0.3, 2>, <0.3, 0>,
  <0.9, 0.6>, <1.9, 0.6>, <1.9, 1.4>, <0.9, 1.4>, <0.9, 0.6>
  pigment { Blue } rotate y*-20 translate z*0.5 }
