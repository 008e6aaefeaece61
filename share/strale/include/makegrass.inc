// Strale's makegrass.inc: the same identifiers and values as POV-Ray 3.7's makegrass.inc.
// Grass by macros: one bent blade (MakeBlade), a square patch of random blades as one mesh
// (MakeGrassPatch, optionally written to a file), and a widening field of patches
// (MakePrairie).
#ifndef (makegrass_Inc_Temp)
#declare makegrass_Inc_Temp = version;
#version 3.6;
#ifdef (View_POV_Include_Stack)
  #debug "including makegrass.inc\n"
#end

// Makegrass_Write_Vec: a vector as "<x,y,z>" in the file open as filehandle.
#macro Makegrass_Write_Vec(V)
  #write (filehandle, "<", V.x, ",", V.y, ",", V.z, ">")
#end

// MakeBlade(Smooth, Position, Rotation, Segments, Length, WidthStart, WidthEnd, FoldDepth,
//           StartBend, Bend, BendPower, Fold, ToFile)
// The triangles of one blade (to put inside mesh { }), or written to the file opened as
// filehandle when ToFile is true. The blade starts at Position heading along StartBend and
// bends towards Bend as its parameter t goes from 0 to 1, more slowly for a higher BendPower;
// its width narrows linearly from WidthStart to WidthEnd. With Fold a middle ridge of depth
// FoldDepth (shrinking to 0 at the tip) gives two faces per row instead of one. The whole
// blade is turned Rotation degrees about y.
#macro MakeBlade(doSmooth, posBlade, rotBlade, segBlade, lBlade, xBladeStart, xBladeEnd, zBladeStart,
                 startBend, vBend, pwBend, dofold, dofile)
  #local Step = lBlade / segBlade;
  #local Across = (dofold = true ? 3 : 2);   // points per row
  #local Rows = segBlade + 1;
  #local Total = Across * Rows;
  #local P = array[Total]
  #local N = array[Total]
  // the row at the root
  #local P[0] = vaxis_rotate(-x * xBladeStart, y, rotBlade) + posBlade;
  #if (dofold = true)
    #local P[1] = vaxis_rotate(z * zBladeStart, y, rotBlade) + posBlade;
  #end
  #local P[Across - 1] = vaxis_rotate(x * xBladeStart, y, rotBlade) + posBlade;
  // the spine walks Step at a time, turning towards vBend more and more
  #local Spine = vnormalize(startBend) * Step;
  #for (Row, 1, Rows - 1)
    #local T = Row / segBlade;
    #local Spine = Spine + Step * vnormalize(vnormalize(Spine) + vBend * pow(T, pwBend));
    #local Half_Width = xBladeStart + T * (xBladeEnd - xBladeStart);
    #local P[Row * Across] = vaxis_rotate(Spine - x * Half_Width, y, rotBlade) + posBlade;
    #if (dofold = true)
      #local P[Row * Across + 1] = vaxis_rotate(Spine + z * (zBladeStart * (1 - T)), y, rotBlade) + posBlade;
    #end
    #local P[Row * Across + Across - 1] = vaxis_rotate(Spine + x * Half_Width, y, rotBlade) + posBlade;
  #end
  #if (doSmooth = true)
    // vertex normals: the mean of the cross products of the fan of neighbours around each
    // point, taken in turn from the upper right neighbour round the clock
    #local Ring = array[9] { <1, 1>, <1, 0>, <1, -1>, <0, -1>, <-1, -1>, <-1, 0>, <-1, 1>, <0, 1>, <1, 1> }
    #for (Q, 0, Total - 1)
      #local I = mod(Q, Across);
      #local J = (Q - I) / Across;
      #local Sum = <0, 0, 0>;
      #local Terms = 0;
      #for (K, 0, 7)
        #local A = Ring[K + 1];
        #local B = Ring[K];
        #if (I + A.u >= 0 & I + A.u < Across & J + A.v >= 0 & J + A.v < Rows
             & I + B.u >= 0 & I + B.u < Across & J + B.v >= 0 & J + B.v < Rows)
          #local Sum = Sum + vcross(P[Q] - P[Q + A.u + A.v * Across], P[Q + B.u + B.v * Across] - P[Q]);
          #local Terms = Terms + 1;
        #end
      #end
      #local N[Q] = Sum / Terms;
    #end
  #end
  // two triangles per cell between a row and the next
  #for (Q, 0, Across * (Rows - 1) - 2)
    #if (mod(Q, Across) < Across - 1)
      #local Q1 = Q + 1;
      #local Q2 = Q + Across;
      #local Q3 = Q + Across + 1;
      #if (doSmooth = true)
        #if (dofile = true)
          #write (filehandle, "smooth_triangle{") Makegrass_Write_Vec(P[Q]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q1]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q1])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q3]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q3])
          #write (filehandle, "}\n")
          #write (filehandle, "smooth_triangle{") Makegrass_Write_Vec(P[Q]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q2]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q2])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q3]) #write (filehandle, ",") Makegrass_Write_Vec(N[Q3])
          #write (filehandle, "}\n")
        #else
          smooth_triangle { P[Q], N[Q], P[Q1], N[Q1], P[Q3], N[Q3] }
          smooth_triangle { P[Q], N[Q], P[Q2], N[Q2], P[Q3], N[Q3] }
        #end
      #else
        #if (dofile = true)
          #write (filehandle, "triangle{") Makegrass_Write_Vec(P[Q]) #write (filehandle, ",") Makegrass_Write_Vec(P[Q1])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q3]) #write (filehandle, "}\n")
          #write (filehandle, "triangle{") Makegrass_Write_Vec(P[Q]) #write (filehandle, ",") Makegrass_Write_Vec(P[Q2])
          #write (filehandle, ",") Makegrass_Write_Vec(P[Q3]) #write (filehandle, "}\n")
        #else
          triangle { P[Q], P[Q1], P[Q3] }
          triangle { P[Q], P[Q2], P[Q3] }
        #end
      #end
    #end
  #end
#end

// MakeGrassPatch(Size, BladesPerSide, Rotation, Segments, Length, Width, WidthEnd, Smooth,
//                StartBend, Bend, BendPower, Seed, PositionJitter, RotationJitter, ScaleJitter,
//                BendJitter, Fold, ToFile, FileName)
// A Size x Size patch centred on the origin, of BladesPerSide^2 blades on a jittered grid,
// each randomly turned, scaled and bent (Bend plus a random part scaled by BendJitter). As a
// mesh, or written to FileName as mesh text when ToFile is true.
#macro MakeGrassPatch(lPatch, nBlade, ryBlade, segBlade, lBlade, wBlade, wBladeEnd, doSmooth, startBend,
                      vBend, pwBend, rd, stdposBlade, stdrotBlade, stdBlade, stdBend, dofold, dofile, fname)
  #if (dofile = true)
    #warning concat(fname, " mesh file creation starts\n")
    #fopen filehandle fname write
    #write (filehandle, "mesh{\n")
  #else
    mesh {
  #end
  #local Spacing = lPatch / (nBlade - 1);
  #local Stream = seed(rd);
  #for (Row, 0, nBlade - 1)
    #for (Column, 0, nBlade - 1)
      // the draws come in this order: position x, z, rotation, scale, then the bend x, y, z
      #local Jitter_X = Spacing * (0.5 - rand(Stream)) * stdposBlade;
      #local Jitter_Z = Spacing * (0.5 - rand(Stream)) * stdposBlade;
      #local Where = <Column * Spacing, 0, Row * Spacing> + <Jitter_X, 0, Jitter_Z>;
      #local Turn = ryBlade + (0.5 - rand(Stream)) * stdrotBlade;
      #local Size = max(0.5, (0.5 - rand(Stream)) * stdBlade * 2);
      #local Bend = vBend + <(0.5 - rand(Stream)) * 0.3, 0.5 - rand(Stream), rand(Stream)> * stdBend;
      MakeBlade(doSmooth, Where, Turn, segBlade, lBlade * Size, wBlade * Size, wBladeEnd * Size,
                wBlade * Size * 0.5, startBend, Bend, pwBend, dofold, dofile)
      #warning concat("blade ", str(Row * nBlade + Column + 1, 0, 0), "/", str(nBlade * nBlade, 0, 0), "\n")
    #end
  #end
  #if (dofile = true)
    #write (filehandle, "translate <", -lPatch / 2, ",0,", -lPatch / 2, ">}\n")
    #fclose filehandle
    #warning concat(fname, " file created\n")
  #else
      translate <-lPatch / 2, 0, -lPatch / 2>
    }
  #end
#end

// MakePrairie(Size, First, Add, Lines, Patch, Seed, ScaleJitter, RotationJitter, Test)
// Lines rows of copies of Patch along +z, the first row First patches wide and each next one
// Add wider, each copy randomly scaled and turned about y. Test puts flat red discs (spheres)
// in place of the patches, for a quick look at the layout.
#macro MakePrairie(lPatch, nxPrairie, addPatches, nzPrairie, objectPatch, rd, stdscale, stdrotate, doTest)
  union {
    #local Stream = seed(rd);
    #local Across = nxPrairie;
    #for (Line, 0, nzPrairie - 1)
      #for (Column, 0, Across - 1)
        #local Growth = 1 + stdscale * rand(Stream);
        #local Turn = y * 360 * (0.5 - rand(Stream)) * stdrotate;
        #if (doTest = true)
          sphere {
            0, lPatch * 0.5 pigment { rgb <1, 0, 0> } scale <1, 0.2, 1>
            scale Growth rotate Turn translate <Column - (Across - 1) * 0.5, 0, Line> * lPatch
          }
        #else
          object { objectPatch scale Growth rotate Turn translate <-(Across - 1) * 0.5 + Column, 0, Line> * lPatch }
        #end
      #end
      #local Across = Across + addPatches;
    #end
  }
#end

#version makegrass_Inc_Temp;
#end
