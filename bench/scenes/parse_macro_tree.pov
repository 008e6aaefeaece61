// Parse benchmark: recursive macros building a ternary tree of unions (3^9 leaves).
camera { location <0, 5, -20> look_at <0, 5, 0> }
light_source { <10, 20, -10> rgb 1 }
#macro Branch(Depth, Len)
  #if (Depth = 0)
    sphere { 0, Len * 0.5 }
  #else
    union {
      cylinder { 0, y * Len, Len * 0.1 }
      object { Branch(Depth - 1, Len * 0.7) rotate z * 35 translate y * Len }
      object { Branch(Depth - 1, Len * 0.7) rotate <0, 120, 35> translate y * Len }
      object { Branch(Depth - 1, Len * 0.7) rotate <0, 240, 35> translate y * Len }
    }
  #end
#end
object { Branch(9, 3) pigment { rgb <0.4, 0.7, 0.3> } }
