// Included by control.pov: a #local here lives only while this file is read.
#local IncLocal = 5;
#declare IncGlobal = IncLocal * 2;
#debug concat("inside include IncLocal = ", str(IncLocal, 0, 0), " L = ", str(L, 0, 0), "\n")
#local L = 30;
#debug concat("include-local L = ", str(L, 0, 0), "\n")
