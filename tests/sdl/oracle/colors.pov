// Colour probes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#macro PC(Name, C) #debug concat(Name, " = <", vstr(5, C, ", ", 0, 6), ">\n") #end
PC("Red", Red)
PC("Clear", Clear)
PC("BrightGold", BrightGold)
PC("Gray50", Gray50)
PC("MandarinOrange", MandarinOrange)
PC("rgb float", rgb 0.5)
PC("color float", color 0.5)
PC("rgb expression", rgb <1,0,0> + 0.5)
PC("rgbf", rgbf <0.1, 0.2, 0.3, 0.4>)
PC("rgbt", rgbt <0.1, 0.2, 0.3, 0.4>)
PC("rgbft", rgbft <0.1, 0.2, 0.3, 0.4, 0.5>)
PC("keyword group", color red 0.25 green 0.5 blue 0.75)
PC("keyword after id", color Red filter 0.5)
PC("keyword after rgb", rgb <0.1, 0.2, 0.3> transmit 0.7)
PC("colour arithmetic", White * 0.5 + Blue * 0.25)
PC("colour plus float", White + 0.1)
PC("colour times vector", Red * <0.5, 1, 1>)
PC("srgb", srgb <0.5, 0.2, 1>)
PC("srgbft", srgbft <0.5, 0.2, 1, 0.3, 0.4>)
#declare C = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;
#debug concat("components = ", str(C.red, 0, 3), " ", str(C.green, 0, 3), " ", str(C.blue, 0, 3), " ", str(C.filter, 0, 3), " ", str(C.transmit, 0, 3), "\n")
#debug concat("xyz components = ", str(C.x, 0, 3), " ", str(C.y, 0, 3), " ", str(C.z, 0, 3), " ", str(C.t, 0, 3), "\n")
#declare HSV = CRGB2HSV(rgb <0.2, 0.4, 0.8>);
PC("CRGB2HSV", HSV)
PC("CHSV2RGB", CHSV2RGB(<220, 0.75, 0.8>))
PC("CH2RGB", CH2RGB(200))
PC("CHSL2RGB", CHSL2RGB(<100, 0.5, 0.4>))
PC("CRGB2HSL", CRGB2HSL(rgb <0.2, 0.4, 0.8>))
