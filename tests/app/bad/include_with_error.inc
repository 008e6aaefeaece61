// included by error_in_include.pov
#declare Y = 2;
box { <0,0,0> <1,1,1> translate pigment { rgb 1 } }
