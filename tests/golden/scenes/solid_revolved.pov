// Golden scene: lathes of every spline kind, closed and open sors, sphere sweeps of every kind.
camera { location <0, 3, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -0.5 pigment { checker rgb 0.8 rgb 0.5 } }
lathe { linear_spline 5, <0.5, 0>, <1, 0>, <0.7, 1>, <0.3, 1.5>, <0.5, 0> translate <-3, 0, 0> pigment { rgb <1, 0.3, 0.2> } }
lathe { quadratic_spline 6, <0, 0>, <0.8, 0>, <1, 0.8>, <0.4, 1.4>, <0.7, 2>, <0, 2.2> translate <-1, 0, 0> pigment { rgb <0.3, 1, 0.3> } finish { phong 0.5 } }
lathe { cubic_spline 7, <0.1, -0.3>, <0.3, 0>, <1, 0.3>, <0.5, 1>, <0.8, 1.8>, <0.2, 2>, <0, 2.5> translate <1, 0, 0> pigment { rgb <0.3, 0.5, 1> } finish { phong 0.5 } }
lathe { bezier_spline 8, <0, 0>, <1.5, 0>, <0, 1>, <1, 1.5>, <1, 1.5>, <0.5, 1.8>, <0.3, 2.2>, <0, 2.2> translate <3, 0, 0> pigment { rgb <1, 1, 0.3> } finish { phong 0.5 } }
sor { 7, <0.2, -0.5>, <0.6, 0>, <1.1, 0.4>, <0.5, 1>, <0.9, 1.6>, <0.3, 2>, <0.7, 2.5> translate <0, 0, 3> pigment { rgb <1, 0.5, 1> } finish { phong 0.5 } }
sor { 5, <0.2, -0.5>, <0.6, 0>, <1.1, 0.4>, <0.5, 1>, <0.9, 1.6> open translate <-2.5, 0, 2.5> pigment { rgb <0.3, 1, 1> } }
sphere_sweep { linear_spline 4, <-3, 0, 0>, 0.3, <-2, 1, 0>, 0.5, <-1, 0, 0.5>, 0.2, <-0.5, 1, 0>, 0.4
  translate <0, 0, -3> pigment { rgb <1, 0.6, 0.6> } }
sphere_sweep { cubic_spline 6, <0, 0, 0>, 0.2, <0.5, 0, 0>, 0.3, <1, 1, 0>, 0.4, <1.5, 0, 0.5>, 0.2, <2, 1, 0>, 0.3, <2.5, 0, 0>, 0.2
  translate <-1, 0, -3> pigment { rgb <0.6, 1, 0.6> } finish { phong 0.6 } }
sphere_sweep { b_spline 6, <1, -0.5, -2>, 0.2, <1.5, 1.5, -2>, 0.4, <2.5, 0, -2>, 0.4, <3, 1.5, -2>, 0.2, <3.5, 0, -2>, 0.3, <4, 1, -2>, 0.2
  translate <-1, 0, -1> pigment { rgb <0.6, 0.6, 1> } finish { phong 0.6 } }
