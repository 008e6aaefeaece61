// Golden scene: torus, blob (sphere and cylinder components, negative strength, an own
// texture), prisms (cubic outline, conic sweep), superellipsoid and bicubic_patch.
camera { location <0, 4, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.5 } }
torus { 1, 0.3 rotate 60*x translate <-3, 0.5, 0> pigment { rgb <1, 0.3, 0.2> } finish { phong 0.7 } }
blob { threshold 0.5
  sphere { 0, 1, 1 }
  sphere { <0.8, 0.5, 0>, 0.8, 1 }
  cylinder { <-0.5, -0.5, 0>, <0.5, -0.7, 0.8>, 0.5, 1.5 }
  sphere { <0, 0.3, -0.5>, 0.4, -1 }
  pigment { rgb <0.3, 1, 0.3> } finish { phong 0.6 } translate <0, 0.3, 0> }
prism { cubic_spline 0, 1, 7, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>
  scale 0.8 translate <3, -0.5, 0> pigment { rgb <1, 1, 0.3> } }
superellipsoid { <0.3, 0.6> scale 0.7 rotate 30*y translate <-1.5, -0.2, -2.5> pigment { rgb <1, 0.5, 1> } }
prism { conic_sweep linear_spline 0.3, 1, 5, <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>
  rotate 180*x translate <1.8, 0.2, -2.8> scale 0.7 pigment { rgb <0.3, 1, 1> } }
bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4
  <0,0,0>, <0.33,0.5,0>, <0.66,-0.5,0>, <1,0,0>,
  <0,0.5,0.33>, <0.33,1,0.33>, <0.66,0.3,0.33>, <1,0,0.33>,
  <0,0,0.66>, <0.33,-0.8,0.66>, <0.66,0.8,0.66>, <1,0.3,0.66>,
  <0,0,1>, <0.33,0.5,1>, <0.66,0,1>, <1,0,1>
  scale 1.5 translate <-0.5, 0.8, 2> pigment { rgb <1, 0.6, 0.2> } finish { phong 0.5 } }
