// eval_pigment on a few patterns and points.
#declare Probe_Pig = pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgbft <0, 0.5, 1, 0.2, 0.3>] } }
#for (I, 0, 6)
  Probe_V(concat("eval_pigment(gradient, ", str(I, 0, 0), ")"), eval_pigment(Probe_Pig, <I * 0.17, 0.3, 0>))
#end
Probe_V("eval_pigment(granite)", eval_pigment(pigment { granite color_map { [0 rgb 0] [1 rgb 1] } }, <0.3, 0.2, 0.1>))
