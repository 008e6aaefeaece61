// Strale's stars.inc: the same identifiers and values as POV-Ray 3.7's stars.inc.
// Star field textures.
#ifndef (Stars_Inc_Temp)
  #declare Stars_Inc_Temp = version;
  #version 3.5;
  #declare Starfield1 = texture {
    pigment {
      granite
      color_map {
        [0 0.27 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.27 0.28 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.28 0.47 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.47 0.48 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.48 0.68 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.68 0.69 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.69 0.88 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.88 0.89 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.89 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #declare Starfield2 = texture {
    pigment {
      granite
      color_map {
        [0 0.27 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.27 0.285 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.285 0.47 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.47 0.485 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.485 0.68 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.68 0.695 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.695 0.88 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.88 0.895 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.895 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #declare Starfield3 = texture {
    pigment {
      granite
      color_map {
        [0 0.27 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.27 0.29 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.29 0.47 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.47 0.49 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.49 0.68 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.68 0.7 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.7 0.88 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.88 0.9 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.9 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #declare Starfield4 = texture {
    pigment {
      granite
      color_map {
        [0 0.27 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.27 0.3 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.3 0.47 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.47 0.5 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.5 0.67 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.67 0.7 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.7 0.87 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.87 0.9 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.9 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #declare Starfield5 = texture {
    pigment {
      granite
      color_map {
        [0 0.26 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.26 0.3 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.3 0.46 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.46 0.5 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.5 0.66 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.66 0.7 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.7 0.86 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.86 0.9 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.9 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #declare Starfield6 = texture {
    pigment {
      granite
      color_map {
        [0 0.25 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.25 0.3 color rgb <0.5, 0.5, 0.4> color rgb <0.8, 0.8, 0.4>]
        [0.3 0.45 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.45 0.5 color rgb <0.4, 0.4, 0.5> color rgb <0.4, 0.4, 0.8>]
        [0.5 0.65 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.65 0.7 color rgb <0.5, 0.4, 0.4> color rgb <0.8, 0.4, 0.4>]
        [0.7 0.85 color rgb <0, 0, 0> color rgb <0, 0, 0>]
        [0.85 0.9 color rgb <0.5, 0.5, 0.5> color rgb <1, 1, 1>]
        [0.9 1 color rgb <0, 0, 0> color rgb <0, 0, 0>]
      }
      turbulence 1 sine_wave
      scale 0.5
    }
    finish { diffuse 0 ambient 1 }
  }
  #version Stars_Inc_Temp;
#end
