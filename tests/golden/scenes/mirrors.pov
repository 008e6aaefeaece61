// Two facing mirrors: deep recursion bounded by max_trace_level and adc_bailout.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0.01 }
camera { location <0.5, 1.2, -2.5> look_at <0, 1, 2> }
light_source { <0, 4, 0> White }
plane { y, 0 pigment { checker White, Gray30 scale 0.5 } }
plane { z, 3 pigment { Gray10 } finish { reflection 0.9 } }
plane { z, -3 pigment { Gray10 } finish { reflection 0.9 } }
sphere { <0, 1, 0>, 0.5 pigment { Orange } }
