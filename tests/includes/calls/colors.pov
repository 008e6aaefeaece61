// Calls of colors.inc's colour-space macros over a few colours (hue in degrees).
#declare Probe_Cols = array[6] { rgb <1, 0, 0>, rgb <0.2, 0.6, 0.4>, rgbft <0.9, 0.8, 0.1, 0.2, 0.3>, rgb 0.5, rgb <0.1, 0.2, 0.9>, rgb <0.7, 0.3, 0.7> }
#for (I, 0, 5)
  #local C = Probe_Cols[I];
  Probe_V(concat("CRGB2HSL ", str(I, 0, 0)), CRGB2HSL(C))
  Probe_V(concat("CRGB2HSV ", str(I, 0, 0)), CRGB2HSV(C))
  #local Hi = max(C.red, C.green, C.blue);
  #local Lo = min(C.red, C.green, C.blue);
  #if (Hi > Lo) Probe_V(concat("CRGB2H ", str(I, 0, 0)), CRGB2H(C, Hi, Hi - Lo)) #end
  Probe_V(concat("CHSL2RGB ", str(I, 0, 0)), CHSL2RGB(<I * 61, 0.7, 0.4>))
  Probe_V(concat("CHSV2RGB ", str(I, 0, 0)), CHSV2RGB(<I * 61, 0.7, 0.4>))
  Probe_V(concat("CH2RGB ", str(I, 0, 0)), CH2RGB(I * 61))
#end
