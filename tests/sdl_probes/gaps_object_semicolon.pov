// A #declare of an object may end with a ;
#declare O = sphere { 0, 2 };
#macro MakeBox(R) box { -R, R } #end
#declare B = MakeBox(3);
#debug concat(str(max_extent(O).x, 0, 3), " ", str(max_extent(B).y, 0, 3), "\n")
