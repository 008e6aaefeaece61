// Warps and turbulence on a pigment with a pigment_map or average move its entries too; the
// pigment map's own transform does as well (measured with povray).
#declare E = pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } scale 4 }
#declare P1 = function { pigment { gradient y pigment_map { [0 E] [1 E] } warp { repeat x*0.5 } } }
#declare P2 = function { pigment { average pigment_map { [1 E] } warp { repeat x*0.5 } } }
#declare P3 = function { pigment { gradient y pigment_map { [0 E] [1 E] } translate x*0.3 } }
#declare P4 = function { pigment { gradient y pigment_map { [0 E] [1 E] } turbulence 0.5 } }
#declare I = 0;
#while (I < 6)
  #declare X = 0.1 + I*0.37;
  #declare A = P1(X,0.2,0); #declare B = P2(X,0.2,0); #declare C = P3(X,0.2,0); #declare D = P4(X,0.2,0);
  #debug concat(str(X,0,3), " ", str(A.red,0,4), " ", str(B.red,0,4), " ", str(C.red,0,4), " ", str(D.red,0,4), "\n")
  #declare I = I + 1;
#end
#declare T = function { pigment { hexagon rgb 1, rgb 0.5, rgb 0 turbulence 0.4*x octaves 2 } }
#declare K = function { pigment { checker rgb 1, rgb 0 turbulence 0.6 } }
#declare I = 0; #while (I < 8) #declare Q = <I*0.31 - 1.2, 0.7 - I*0.17, 0.1>; #declare A = T(Q.x, Q.y, Q.z); #declare B = K(Q.x, Q.y, Q.z); #debug concat("warped lists ", vstr(3, A, ",", 0, 4), " ", vstr(3, B, ",", 0, 4), "\n") #declare I = I + 1; #end
