// POV-Ray 3.7's default colours of patterns written without a colour map or list: the
// pigment functions at pseudo-random points (measured; src/shading/pattern.cpp default_color_map).
#declare S = seed(11);
#declare F0 = function { pigment { agate } }
#declare F1 = function { pigment { bozo } }
#declare F2 = function { pigment { marble } }
#declare F3 = function { pigment { wood } }
#declare F4 = function { pigment { radial } }
#declare F5 = function { pigment { mandel 30 } }
#declare F6 = function { pigment { brick } }
#declare F7 = function { pigment { brick color rgb <1,0,0> } }
#declare F8 = function { pigment { checker } }
#declare F9 = function { pigment { hexagon } }
#declare F10 = function { pigment { gradient x } }
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F0(Q.x, Q.y, Q.z);
  #debug concat("agate ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F1(Q.x, Q.y, Q.z);
  #debug concat("bozo ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F2(Q.x, Q.y, Q.z);
  #debug concat("marble ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F3(Q.x, Q.y, Q.z);
  #debug concat("wood ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F4(Q.x, Q.y, Q.z);
  #debug concat("radial ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F5(Q.x, Q.y, Q.z);
  #debug concat("mandel 30 ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F6(Q.x, Q.y, Q.z);
  #debug concat("brick ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F7(Q.x, Q.y, Q.z);
  #debug concat("brick color rgb <1,0,0> ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F8(Q.x, Q.y, Q.z);
  #debug concat("checker ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F9(Q.x, Q.y, Q.z);
  #debug concat("hexagon ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
#declare K = 0;
#while (K < 25)
  #declare Q = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
  #declare C = F10(Q.x, Q.y, Q.z);
  #debug concat("gradient x ", vstr(3, C, ",", 0, 3), "\n")
  #declare K = K + 1;
#end
