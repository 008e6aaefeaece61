// A furnished room for the hierarchical radiosity solver's scale figure (bench/radiosity.sh):
// walls, floor and ceiling as one box seen from inside, a ceiling lamp that emits, a table with
// four legs, chairs, a shelf with books, a bowl of spheres and a lamp stand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.5, 1.6, -3.6> look_at <0, 0.8, 0.5> angle 70 }

#declare Wall = texture { pigment { rgb <0.85, 0.82, 0.75> } finish { diffuse 0.8 ambient 0 } }
#declare Wood = texture { pigment { rgb <0.55, 0.35, 0.2> } finish { diffuse 0.7 ambient 0 } }
#declare Cloth = texture { pigment { rgb <0.2, 0.35, 0.6> } finish { diffuse 0.7 ambient 0 } }

// The room: 8 x 3 x 8, lit from a panel in the ceiling.
box { <-4, 0, -4>, <4, 3, 4> texture { Wall } }
box { <-1, 2.98, -1>, <1, 2.99, 1> pigment { rgb 1 } finish { emission 4 diffuse 0 ambient 0 } }

#macro Table(P)
  union {
    box { <-1, 0.72, -0.6>, <1, 0.76, 0.6> }
    #for (i, 0, 3)
      box { <-0.04, 0, -0.04>, <0.04, 0.72, 0.04>
            translate <(mod(i, 2) * 2 - 1) * 0.9, 0, (div(i, 2) * 2 - 1) * 0.5> }
    #end
    texture { Wood } translate P
  }
#end
#macro Chair(P, A)
  union {
    box { <-0.22, 0.42, -0.22>, <0.22, 0.46, 0.22> }
    box { <-0.22, 0.46, 0.18>, <0.22, 0.95, 0.22> }
    #for (i, 0, 3)
      cylinder { <(mod(i, 2) * 2 - 1) * 0.19, 0, (div(i, 2) * 2 - 1) * 0.19>,
                 <(mod(i, 2) * 2 - 1) * 0.19, 0.42, (div(i, 2) * 2 - 1) * 0.19>, 0.025 }
    #end
    texture { Cloth } rotate A * y translate P
  }
#end

Table(<0, 0, 0.5>)
Chair(<0, 0, 1.5>, 0)
Chair(<0, 0, -0.5>, 180)
Chair(<-1.4, 0, 0.5>, 90)
Chair(<1.4, 0, 0.5>, -90)
// A shelf with books against the back wall.
box { <-3, 0, 3.6>, <-1, 2, 4> texture { Wood } }
#for (i, 0, 11)
  box { <-2.9 + i * 0.15, 1.2, 3.3>, <-2.78 + i * 0.15, 1.5 + mod(i, 3) * 0.05, 3.6>
        pigment { rgb <mod(i, 3) / 2, mod(i + 1, 3) / 2, mod(i + 2, 3) / 2> }
        finish { diffuse 0.7 ambient 0 } }
#end
// A bowl of fruit and a lamp stand.
#for (i, 0, 4)
  sphere { <-0.3 + i * 0.15, 0.82, 0.5>, 0.06 pigment { rgb <0.9, 0.5 - i * 0.08, 0.1> }
           finish { diffuse 0.7 ambient 0 } }
#end
union {
  cylinder { <3, 0, 3>, <3, 1.5, 3>, 0.03 }
  cone { <3, 1.5, 3>, 0.25, <3, 1.8, 3>, 0.1 open }
  disc { <3, 0.01, 3>, y, 0.25 }
  pigment { rgb 0.9 } finish { diffuse 0.7 ambient 0 }
}
