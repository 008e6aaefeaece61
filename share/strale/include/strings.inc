// Strale's strings.inc: the same identifiers and values as POV-Ray 3.7's strings.inc.
// Macros that write colours, vectors and triangles as scene-language text, and that run text
// as scene code.
#ifndef (STRINGS_INC_TEMP)
#declare STRINGS_INC_TEMP = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including strings.inc\n"
#end

// Colours as text, each component formatted by str(C, MinLen, Padding).
#macro CRGBFTStr(C, MinLen, Padding)
  concat("color rgbft < ", str(C.red, MinLen, Padding), ", ", str(C.green, MinLen, Padding),
         ", ", str(C.blue, MinLen, Padding), ", ", str(C.filter, MinLen, Padding),
         ", ", str(C.transmit, MinLen, Padding), ">")
#end
#macro CRGBStr(C, MinLen, Padding)
  concat("color rgb <   ", str(C.red, MinLen, Padding), ", ", str(C.green, MinLen, Padding),
         ", ", str(C.blue, MinLen, Padding), ">")
#end

// Parse_String(Text): runs Text as scene code, through a file parse_string.tmp written in the
// current folder (so the scene must be allowed to write there).
#macro Parse_String(String)
  #fopen Parse_String_File "parse_string.tmp" write
  #write (Parse_String_File, String)
  #fclose Parse_String_File
  #include "parse_string.tmp"
#end

// Numbers and vectors with all significant digits (precision -1), or with a given width L and
// precision P; vectors in angle brackets.
#macro Str(A) str(A, 0, -1) #end
#macro VStr2D(V) concat("<", vstr(2, V, ",", 0, -1), ">") #end
#macro VStr(V) concat("<", vstr(3, V, ",", 0, -1), ">") #end
#macro Vstr2D(V, L, P) concat("<", vstr(2, V, ",", L, P), ">") #end
#macro Vstr(V, L, P) concat("<", vstr(3, V, ",", L, P), ">") #end

// Triangles as text, for writing mesh files.
#macro Triangle_Str(A, B, C)
  concat("triangle {", VStr(A), ",", VStr(B), ",", VStr(C), "}")
#end
#macro Smooth_Triangle_Str(A, NA, B, NB, C, NC)
  concat("smooth_triangle {", VStr(A), ",", VStr(NA), ",", VStr(B), ",", VStr(NB), ",",
         VStr(C), ",", VStr(NC), "}")
#end

#version STRINGS_INC_TEMP;
#end
