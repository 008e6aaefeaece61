// Strale's stones.inc: the same identifiers and values as POV-Ray 3.7's stones.inc.
// Includes stones1.inc and stones2.inc: the full set of stone textures.
#ifndef (Stones_Inc_Temp)
  #declare Stones_Inc_Temp = version;
  #version 3.5;
  #ifdef (View_POV_Include_Stack)
    #debug "including stones.inc\n"
  #end
  #include "stones1.inc"
  #include "stones2.inc"
  #version Stones_Inc_Temp;
#end
