// Strale's stdinc.inc: the same identifiers and values as POV-Ray 3.7's stdinc.inc.
// Includes the most used standard files at once.
#ifndef (STDINC_INC_TEMP)
  #declare STDINC_INC_TEMP = version;
  #version 3.5;
  #ifdef (View_POV_Include_Stack)
    #debug "including stdinc.inc\n"
  #end
  #include "colors.inc"
  #include "shapes.inc"
  #include "transforms.inc"
  #include "consts.inc"
  #include "functions.inc"
  #include "math.inc"
  #include "rand.inc"
  #version STDINC_INC_TEMP;
#end
