// Calls of textures.inc's pattern macros, each seen through a pattern function.
#declare Bricks_Fn = Irregular_Bricks_Ptrn(0.05, 2, 0.3, 2)
Probe_Fn(Bricks_Fn, "Irregular_Bricks_Ptrn(0.05, 2, 0.3, 2)")
#declare Bricks_Fn2 = Irregular_Bricks_Ptrn(0.1, 1.5, 0, 4)
Probe_Fn(Bricks_Fn2, "Irregular_Bricks_Ptrn(0.1, 1.5, 0, 4)")
#declare Hex_Fn = function { pattern { Hex_Tiles_Ptrn() scale 0.3 } }
Probe_Fn(Hex_Fn, "Hex_Tiles_Ptrn")
#declare Tiles_Fn = function { pattern { Tiles_Ptrn() scale 0.4 } }
Probe_Fn(Tiles_Fn, "Tiles_Ptrn")
#declare Star_Fn = function { pattern { Star_Ptrn(0.3, 5, 2) rotate 90 * x } }
Probe_Fn(Star_Fn, "Star_Ptrn(0.3, 5, 2)")
#declare Star_Fn2 = function { pattern { Star_Ptrn(0.2, 7, 3) } }
Probe_Fn(Star_Fn2, "Star_Ptrn(0.2, 7, 3)")
