// Strale's stones1.inc: the same identifiers and values as POV-Ray 3.7's stones1.inc.
// Granite and marble textures T_Grnt*, T_Stone1..24 and their colour maps.
#ifndef (Stones1_Inc_Temp)
  #declare Stones1_Inc_Temp = version;
  #version 3.5;
  #ifdef (View_POV_Include_Stack)
    #debug "including stones1.inc\n"
  #end

  // Granite textures T_Grnt0..29, single layers meant to be combined.
  #declare T_Grnt0 = texture {
    pigment {
      granite
      turbulence 0.4
      color_map {
        [0, 0.153 color rgbt <0.729, 0.502, 0.451, 0> color rgbt <0.769, 0.686, 0.592, 0>]
        [0.153, 0.398 color rgbt <0.769, 0.686, 0.592, 0> color rgbt <0.843, 0.753, 0.718, 0>]
        [0.398, 0.559 color rgbt <0.843, 0.753, 0.718, 0> color rgbt <0.78, 0.667, 0.561, 0>]
        [0.559, 0.729 color rgbt <0.78, 0.667, 0.561, 0> color rgbt <0.741, 0.659, 0.576, 0>]
        [0.729, 1.001 color rgbt <0.741, 0.659, 0.576, 0> color rgbt <0.729, 0.502, 0.451, 0>]
      }
    }
  }
  #declare T_Grnt1 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.212 color rgbt <0.898, 0.898, 0.851, 0> color rgbt <0.969, 0.98, 0.875, 0>]
        [0.212, 0.424 color rgbt <0.969, 0.98, 0.875, 0> color rgbt <0.859, 0.859, 0.859, 0>]
        [0.424, 0.627 color rgbt <0.859, 0.859, 0.859, 0> color rgbt <0.992, 0.922, 0.659, 0>]
        [0.627, 0.881 color rgbt <0.992, 0.922, 0.659, 0> color rgbt <0.937, 0.965, 0.902, 0>]
        [0.881, 1.001 color rgbt <0.937, 0.965, 0.902, 0> color rgbt <0.898, 0.898, 0.851, 0>]
      }
    }
  }
  #declare T_Grnt2 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.863, 0.757, 0.596, 0> color rgbt <0.925, 0.792, 0.714, 0>]
        [0.178, 0.356 color rgbt <0.925, 0.792, 0.714, 0> color rgbt <0.871, 0.702, 0.659, 0>]
        [0.356, 0.525 color rgbt <0.871, 0.702, 0.659, 0> color rgbt <0.992, 0.922, 0.659, 0>]
        [0.525, 0.729 color rgbt <0.992, 0.922, 0.659, 0> color rgbt <0.902, 0.812, 0.714, 0>]
        [0.729, 1.001 color rgbt <0.902, 0.812, 0.714, 0> color rgbt <0.863, 0.757, 0.596, 0>]
      }
    }
  }
  #declare T_Grnt3 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.831, 0.631, 0.569, 0> color rgbt <0.925, 0.831, 0.714, 0>]
        [0.178, 0.356 color rgbt <0.925, 0.831, 0.714, 0> color rgbt <0.871, 0.702, 0.659, 0>]
        [0.356, 0.525 color rgbt <0.871, 0.702, 0.659, 0> color rgbt <0.831, 0.631, 0.569, 0>]
        [0.525, 0.729 color rgbt <0.831, 0.631, 0.569, 0> color rgbt <0.937, 0.882, 0.82, 0>]
        [0.729, 1.001 color rgbt <0.937, 0.882, 0.82, 0> color rgbt <0.831, 0.631, 0.569, 0>]
      }
    }
  }
  #declare T_Grnt4 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.804, 0.569, 0.494, 0> color rgbt <0.816, 0.725, 0.537, 0>]
        [0.178, 0.356 color rgbt <0.816, 0.725, 0.537, 0> color rgbt <0.82, 0.58, 0.522, 0>]
        [0.356, 0.525 color rgbt <0.82, 0.58, 0.522, 0> color rgbt <0.882, 0.725, 0.537, 0>]
        [0.525, 0.729 color rgbt <0.882, 0.725, 0.537, 0> color rgbt <0.855, 0.729, 0.584, 0>]
        [0.729, 1.001 color rgbt <0.855, 0.729, 0.584, 0> color rgbt <0.804, 0.569, 0.494, 0>]
      }
    }
  }
  #declare T_Grnt5 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.804, 0.569, 0.494, 0> color rgbt <0.855, 0.729, 0.584, 0>]
        [0.178, 0.356 color rgbt <0.855, 0.729, 0.584, 0> color rgbt <0.667, 0.502, 0.478, 0>]
        [0.356, 0.525 color rgbt <0.667, 0.502, 0.478, 0> color rgbt <0.859, 0.624, 0.545, 0>]
        [0.525, 0.729 color rgbt <0.859, 0.624, 0.545, 0> color rgbt <0.855, 0.729, 0.584, 0>]
        [0.729, 1.001 color rgbt <0.855, 0.729, 0.584, 0> color rgbt <0.804, 0.569, 0.494, 0>]
      }
    }
  }
  #declare T_Grnt6 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.153 color rgbt <0.545, 0.38, 0.345, 0> color rgbt <0.588, 0.475, 0.333, 0>]
        [0.153, 0.398 color rgbt <0.588, 0.475, 0.333, 0> color rgbt <0.675, 0.478, 0.404, 0>]
        [0.398, 0.559 color rgbt <0.675, 0.478, 0.404, 0> color rgbt <0.757, 0.635, 0.522, 0>]
        [0.559, 0.729 color rgbt <0.757, 0.635, 0.522, 0> color rgbt <0.659, 0.549, 0.443, 0>]
        [0.729, 1.001 color rgbt <0.659, 0.549, 0.443, 0> color rgbt <0.545, 0.38, 0.345, 0>]
      }
    }
  }
  #declare T_Grnt7 = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.153 color rgbt <0.439, 0.31, 0.282, 0> color rgbt <0.463, 0.369, 0.259, 0>]
        [0.153, 0.398 color rgbt <0.463, 0.369, 0.259, 0> color rgbt <0.541, 0.369, 0.298, 0>]
        [0.398, 0.559 color rgbt <0.541, 0.369, 0.298, 0> color rgbt <0.573, 0.424, 0.286, 0>]
        [0.559, 0.729 color rgbt <0.573, 0.424, 0.286, 0> color rgbt <0.494, 0.396, 0.306, 0>]
        [0.729, 1.001 color rgbt <0.494, 0.396, 0.306, 0> color rgbt <0.439, 0.31, 0.282, 0>]
      }
    }
  }
  #declare T_Grnt8 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.179 color rgbt <0.843, 0.655, 0.655, 0> color rgbt <0.886, 0.769, 0.627, 0>]
        [0.179, 0.368 color rgbt <0.886, 0.769, 0.627, 0> color rgbt <0.906, 0.82, 0.714, 0>]
        [0.368, 0.538 color rgbt <0.906, 0.82, 0.714, 0> color rgbt <0.851, 0.671, 0.671, 0>]
        [0.538, 0.846 color rgbt <0.851, 0.671, 0.671, 0> color rgbt <0.89, 0.792, 0.675, 0>]
        [0.846, 0.983 color rgbt <0.89, 0.792, 0.675, 0> color rgbt <0.827, 0.612, 0.612, 0>]
        [0.983, 1.001 color rgbt <0.827, 0.612, 0.612, 0> color rgbt <0.843, 0.655, 0.655, 0>]
      }
    }
  }
  #declare T_Grnt9 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.894, 0.886, 0.886, 0> color rgbt <0.745, 0.745, 0.753, 0>]
        [0.154, 0.308 color rgbt <0.745, 0.745, 0.753, 0> color rgbt <0.902, 0.902, 0.859, 0>]
        [0.308, 0.444 color rgbt <0.902, 0.902, 0.859, 0> color rgbt <0.729, 0.706, 0.694, 0>]
        [0.444, 0.615 color rgbt <0.729, 0.706, 0.694, 0> color rgbt <0.588, 0.592, 0.635, 0>]
        [0.615, 0.803 color rgbt <0.588, 0.592, 0.635, 0> color rgbt <0.608, 0.616, 0.659, 0>]
        [0.803, 1.001 color rgbt <0.608, 0.616, 0.659, 0> color rgbt <0.894, 0.886, 0.886, 0>]
      }
    }
  }
  #declare T_Grnt10 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.89, 0.69, 0.69, 0> color rgbt <0.996, 0.835, 0.737, 0>]
        [0.154, 0.308 color rgbt <0.996, 0.835, 0.737, 0> color rgbt <0.745, 0.635, 0.651, 0.004>]
        [0.308, 0.444 color rgbt <0.745, 0.635, 0.651, 0.004> color rgbt <0.733, 0.596, 0.557, 0.004>]
        [0.444, 0.615 color rgbt <0.733, 0.596, 0.557, 0.004> color rgbt <0.996, 0.835, 0.737, 0>]
        [0.615, 0.803 color rgbt <0.996, 0.835, 0.737, 0> color rgbt <0.765, 0.616, 0.659, 0>]
        [0.803, 1.001 color rgbt <0.765, 0.616, 0.659, 0> color rgbt <0.89, 0.69, 0.69, 0>]
      }
    }
  }
  #declare T_Grnt11 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.8, 0.651, 0.557, 0> color rgbt <0.996, 0.835, 0.737, 0>]
        [0.154, 0.308 color rgbt <0.996, 0.835, 0.737, 0> color rgbt <0.8, 0.651, 0.557, 0>]
        [0.308, 0.444 color rgbt <0.8, 0.651, 0.557, 0> color rgbt <0.694, 0.624, 0.604, 0.004>]
        [0.444, 0.615 color rgbt <0.694, 0.624, 0.604, 0.004> color rgbt <0.8, 0.651, 0.557, 0>]
        [0.615, 0.812 color rgbt <0.8, 0.651, 0.557, 0> color rgbt <0.725, 0.655, 0.651, 0>]
        [0.812, 1.001 color rgbt <0.725, 0.655, 0.651, 0> color rgbt <0.8, 0.651, 0.557, 0>]
      }
    }
  }
  #declare T_Grnt12 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.996, 0.969, 0.8, 0> color rgbt <0.996, 0.682, 0.604, 0>]
        [0.154, 0.308 color rgbt <0.996, 0.682, 0.604, 0> color rgbt <0.906, 0.82, 0.714, 0>]
        [0.308, 0.444 color rgbt <0.906, 0.82, 0.714, 0> color rgbt <0.816, 0.631, 0.537, 0>]
        [0.444, 0.615 color rgbt <0.816, 0.631, 0.537, 0> color rgbt <0.89, 0.792, 0.675, 0>]
        [0.615, 0.812 color rgbt <0.89, 0.792, 0.675, 0> color rgbt <0.973, 0.627, 0.627, 0>]
        [0.812, 1.001 color rgbt <0.973, 0.627, 0.627, 0> color rgbt <0.996, 0.969, 0.8, 0>]
      }
    }
  }
  #declare T_Grnt13 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.996, 0.824, 0.78, 0> color rgbt <0.996, 0.698, 0.624, 0>]
        [0.154, 0.308 color rgbt <0.996, 0.698, 0.624, 0> color rgbt <0.906, 0.675, 0.553, 0>]
        [0.308, 0.444 color rgbt <0.906, 0.675, 0.553, 0> color rgbt <0.996, 0.682, 0.604, 0>]
        [0.444, 0.615 color rgbt <0.996, 0.682, 0.604, 0> color rgbt <0.996, 0.824, 0.78, 0>]
        [0.615, 0.812 color rgbt <0.996, 0.824, 0.78, 0> color rgbt <0.973, 0.627, 0.627, 0>]
        [0.812, 1.001 color rgbt <0.973, 0.627, 0.627, 0> color rgbt <0.996, 0.824, 0.78, 0>]
      }
    }
  }
  #declare T_Grnt14 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.69, 0.612, 0.569, 0> color rgbt <0.737, 0.596, 0.522, 0>]
        [0.154, 0.368 color rgbt <0.737, 0.596, 0.522, 0> color rgbt <0.776, 0.702, 0.624, 0>]
        [0.368, 0.538 color rgbt <0.776, 0.702, 0.624, 0> color rgbt <0.796, 0.678, 0.643, 0>]
        [0.538, 0.846 color rgbt <0.796, 0.678, 0.643, 0> color rgbt <0.69, 0.612, 0.569, 0>]
        [0.846, 0.932 color rgbt <0.69, 0.612, 0.569, 0> color rgbt <0.773, 0.612, 0.569, 0>]
        [0.932, 1.001 color rgbt <0.773, 0.612, 0.569, 0> color rgbt <0.69, 0.612, 0.569, 0>]
      }
    }
  }
  #declare T_Grnt15 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.104 color rgbt <0.161, 0.133, 0.118, 0> color rgbt <0.11, 0.082, 0.071, 0>]
        [0.104, 0.252 color rgbt <0.11, 0.082, 0.071, 0> color rgbt <0.161, 0.133, 0.118, 0>]
        [0.252, 0.383 color rgbt <0.161, 0.133, 0.118, 0> color rgbt <0, 0, 0, 0>]
        [0.383, 0.643 color rgbt <0, 0, 0, 0> color rgbt <0.161, 0.133, 0.118, 0>]
        [0.643, 0.783 color rgbt <0.161, 0.133, 0.118, 0> color rgbt <0.22, 0.149, 0.137, 0>]
        [0.783, 0.922 color rgbt <0.22, 0.149, 0.137, 0> color rgbt <0, 0, 0, 0>]
        [0.922, 0.983 color rgbt <0, 0, 0, 0> color rgbt <0.22, 0.149, 0.137, 0>]
        [0.983, 1.001 color rgbt <0.22, 0.149, 0.137, 0> color rgbt <0.161, 0.133, 0.118, 0>]
      }
    }
  }
  #declare T_Grnt16 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.316 color rgbt <0.91, 0.788, 0.788, 0> color rgbt <0.922, 0.914, 0.871, 0>]
        [0.316, 0.453 color rgbt <0.922, 0.914, 0.871, 0> color rgbt <0.894, 0.867, 0.78, 0>]
        [0.453, 0.624 color rgbt <0.894, 0.867, 0.78, 0> color rgbt <0.784, 0.788, 0.788, 0>]
        [0.624, 0.726 color rgbt <0.784, 0.788, 0.788, 0> color rgbt <0.851, 0.812, 0.741, 0>]
        [0.726, 0.863 color rgbt <0.851, 0.812, 0.741, 0> color rgbt <0.647, 0.655, 0.655, 0>]
        [0.863, 1.001 color rgbt <0.647, 0.655, 0.655, 0> color rgbt <0.91, 0.788, 0.788, 0>]
      }
    }
  }
  #declare T_Grnt17 = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.303 color rgbt <0, 0.239, 0, 0> color rgbt <0.333, 0.294, 0, 0>]
        [0.303, 0.588 color rgbt <0.333, 0.294, 0, 0> color rgbt <0, 0.239, 0.341, 0>]
        [0.588, 0.79 color rgbt <0, 0.239, 0.341, 0> color rgbt <0, 0.02, 0, 0>]
        [0.79, 1.001 color rgbt <0, 0.02, 0, 0> color rgbt <0, 0.239, 0, 0>]
      }
    }
  }
  #declare T_Grnt18 = texture {
    pigment {
      granite
      turbulence 0.4
      color_map {
        [0, 0.202 color rgbt <1, 0.718, 0.541, 0> color rgbt <0.89, 0.651, 0.612, 0>]
        [0.202, 0.298 color rgbt <0.89, 0.651, 0.612, 0> color rgbt <1, 0.82, 0.675, 0>]
        [0.298, 0.377 color rgbt <1, 0.82, 0.675, 0> color rgbt <0.89, 0.643, 0.612, 0>]
        [0.377, 0.465 color rgbt <0.89, 0.643, 0.612, 0> color rgbt <0.937, 0.729, 0.561, 0>]
        [0.465, 0.544 color rgbt <0.937, 0.729, 0.561, 0> color rgbt <0.878, 0.604, 0.565, 0>]
        [0.544, 0.64 color rgbt <0.878, 0.604, 0.565, 0> color rgbt <0.984, 0.78, 0.655, 0>]
        [0.64, 0.86 color rgbt <0.984, 0.78, 0.655, 0> color rgbt <1, 0.863, 0.635, 0>]
        [0.86, 0.982 color rgbt <1, 0.863, 0.635, 0> color rgbt <1, 0.765, 0.62, 0>]
        [0.982, 1.001 color rgbt <1, 0.765, 0.62, 0> color rgbt <1, 0.718, 0.541, 0>]
      }
    }
  }
  #declare T_Grnt19 = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.3 color White color DimGray]
        [0.3, 0.4 color DimGray color DimGray]
        [0.4, 0.6 color DimGray color DimGray]
        [0.6, 1 color DimGray color DimGray]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt20 = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.3 color Mica color White]
        [0.3, 0.4 color White color White]
        [0.4, 0.6 color White color White]
        [0.6, 1 color White color White]
      }
    }
    finish { crand 0.02 }
  }
  #declare g1 = color red 0.26 green 0.41 blue 0.31;
  #declare g2 = color red 0.27 green 0.34 blue 0.26;
  #declare g3 = color red 0.13 green 0.29 blue 0.28;
  #declare g4 = color red 0.03 green 0.18 blue 0.08;
  #declare T_Grnt21 = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.1 color White transmit 0.3 color SeaGreen transmit 0.4]
        [0.1, 0.3 color SeaGreen transmit 0.4 color g2 transmit 0.7]
        [0.3, 0.5 color g2 transmit 0.7 color DarkGreen transmit 0.7]
        [0.5, 0.7 color DarkGreen transmit 0.7 color g4 transmit 0.7]
        [0.7, 0.8 color g4 transmit 0.7 color DarkGreen transmit 0.7]
        [0.8, 1 color DarkGreen transmit 0.7 color DarkGreen transmit 0.7]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt22 = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.07 color White color White]
        [0.07, 0.2 color White color DimGray]
        [0.2, 0.3 color DimGray color Clear]
        [0.3, 0.7 color Clear color Clear]
        [0.7, 1 color Clear color DimGray]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt23 = texture {
    pigment {
      marble
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.831, 0.631, 0.569, 0> color rgbt <0.925, 0.831, 0.714, 0>]
        [0.178, 0.356 color rgbt <0.925, 0.831, 0.714, 0> color rgbt <0.871, 0.702, 0.659, 0>]
        [0.356, 0.525 color rgbt <0.871, 0.702, 0.659, 0> color rgbt <0.831, 0.631, 0.569, 0>]
        [0.525, 0.729 color rgbt <0.831, 0.631, 0.569, 0> color rgbt <0.937, 0.882, 0.82, 0>]
        [0.729, 1.001 color rgbt <0.937, 0.882, 0.82, 0> color rgbt <0.831, 0.631, 0.569, 0>]
      }
    }
  }
  #declare T_Grnt24 = texture {
    pigment {
      marble
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.894, 0.886, 0.886, 0> color rgbt <0.745, 0.745, 0.753, 0>]
        [0.154, 0.308 color rgbt <0.745, 0.745, 0.753, 0> color rgbt <0.902, 0.902, 0.859, 0>]
        [0.308, 0.444 color rgbt <0.902, 0.902, 0.859, 0> color rgbt <0.729, 0.706, 0.694, 0>]
        [0.444, 0.615 color rgbt <0.729, 0.706, 0.694, 0> color rgbt <0.588, 0.592, 0.635, 0>]
        [0.615, 0.803 color rgbt <0.588, 0.592, 0.635, 0> color rgbt <0.608, 0.616, 0.659, 0>]
        [0.803, 1.001 color rgbt <0.608, 0.616, 0.659, 0> color rgbt <0.894, 0.886, 0.886, 0>]
      }
    }
  }
  #declare T_Grnt25 = texture {
    pigment {
      marble
      turbulence 0.7
      color_map {
        [0, 0.168 color rgbt <0.824, 0.725, 0.584, 0> color rgbt <0.514, 0.584, 0.533, 0>]
        [0.168, 0.301 color rgbt <0.514, 0.584, 0.533, 0> color rgbt <0.298, 0.376, 0.318, 0>]
        [0.301, 0.398 color rgbt <0.298, 0.376, 0.318, 0> color rgbt <0.263, 0.337, 0.282, 0>]
        [0.398, 0.558 color rgbt <0.263, 0.337, 0.282, 0> color rgbt <0.431, 0.506, 0.451, 0>]
        [0.558, 0.655 color rgbt <0.431, 0.506, 0.451, 0> color rgbt <0.529, 0.631, 0.471, 0>]
        [0.655, 0.735 color rgbt <0.529, 0.631, 0.471, 0> color rgbt <0.333, 0.376, 0.318, 0>]
        [0.735, 0.823 color rgbt <0.333, 0.376, 0.318, 0> color rgbt <0.298, 0.376, 0.318, 0>]
        [0.823, 0.876 color rgbt <0.298, 0.376, 0.318, 0> color rgbt <0.416, 0.376, 0.318, 0>]
        [0.876, 0.929 color rgbt <0.416, 0.376, 0.318, 0> color rgbt <0.416, 0.376, 0.318, 0>]
        [0.929, 1.001 color rgbt <0.416, 0.376, 0.318, 0> color rgbt <0.824, 0.725, 0.584, 0>]
      }
    }
  }
  #declare T_Grnt26 = texture {
    pigment {
      granite
      color_map {
        [0, 0.241 color rgbt <0.973, 0.973, 0.976, 0> color rgbt <0.973, 0.973, 0.976, 0>]
        [0.241, 0.284 color rgbt <0.973, 0.973, 0.976, 0> color rgbt <0.6, 0.741, 0.608, 0>]
        [0.284, 0.336 color rgbt <0.6, 0.741, 0.608, 0> color rgbt <0.82, 0.643, 0.537, 0>]
        [0.336, 0.474 color rgbt <0.82, 0.643, 0.537, 0> color rgbt <0.886, 0.78, 0.714, 0>]
        [0.474, 0.81 color rgbt <0.886, 0.78, 0.714, 0> color rgbt <0.996, 0.643, 0.537, 0>]
        [0.81, 0.836 color rgbt <0.996, 0.643, 0.537, 0> color rgbt <0.973, 0.973, 0.976, 0>]
        [0.836, 1.001 color rgbt <0.973, 0.973, 0.976, 0> color rgbt <0.973, 0.973, 0.976, 0>]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt27 = texture {
    pigment {
      granite
      color_map {
        [0, 0.043 color rgbt <0.773, 0.647, 0.569, 0> color rgbt <0.431, 0.322, 0.227, 0>]
        [0.043, 0.113 color rgbt <0.431, 0.322, 0.227, 0> color rgbt <0.278, 0.282, 0.216, 0>]
        [0.113, 0.304 color rgbt <0.278, 0.282, 0.216, 0> color rgbt <0.278, 0.282, 0.216, 0>]
        [0.304, 0.426 color rgbt <0.278, 0.282, 0.216, 0> color rgbt <0.459, 0.341, 0.243, 0>]
        [0.426, 0.843 color rgbt <0.459, 0.341, 0.243, 0> color rgbt <0.459, 0.341, 0.243, 0>]
        [0.843, 0.878 color rgbt <0.459, 0.341, 0.243, 0> color rgbt <0.459, 0.341, 0.243, 0>]
        [0.878, 0.983 color rgbt <0.459, 0.341, 0.243, 0> color rgbt <0.278, 0.282, 0.216, 0>]
        [0.983, 1.001 color rgbt <0.278, 0.282, 0.216, 0> color rgbt <0.773, 0.647, 0.569, 0>]
      }
    }
  }
  #declare T_Grnt28 = texture {
    pigment {
      marble
      turbulence 0.7
      color_map {
        [0, 0.155 color rgbt <0.686, 0.235, 0.282, 0> color rgbt <0.686, 0.235, 0.282, 0>]
        [0.155, 0.328 color rgbt <0.686, 0.235, 0.282, 0> color rgbt <0.494, 0.243, 0.294, 0>]
        [0.328, 0.474 color rgbt <0.494, 0.243, 0.294, 0> color rgbt <0.769, 0.329, 0.373, 0>]
        [0.474, 0.647 color rgbt <0.769, 0.329, 0.373, 0> color rgbt <0.769, 0.329, 0.373, 0>]
        [0.647, 0.81 color rgbt <0.769, 0.329, 0.373, 0> color rgbt <0.686, 0.235, 0.282, 0>]
        [0.81, 0.922 color rgbt <0.686, 0.235, 0.282, 0> color rgbt <0.792, 0.388, 0.427, 0>]
        [0.922, 1.001 color rgbt <0.792, 0.388, 0.427, 0> color rgbt <0.686, 0.235, 0.282, 0>]
      }
    }
    finish { crand 0.03 }
  }
  #declare T_Grnt29 = texture {
    pigment {
      marble
      turbulence 0.5
      color_map {
        [0, 0.053 color rgbt <0.784, 0.627, 0.522, 0> color rgbt <0.784, 0.627, 0.624, 0>]
        [0.053, 0.263 color rgbt <0.784, 0.627, 0.624, 0> color rgbt <0.824, 0.557, 0.376, 0>]
        [0.263, 0.281 color rgbt <0.824, 0.557, 0.376, 0> color rgbt <0.643, 0.38, 0.376, 0>]
        [0.281, 0.325 color rgbt <0.643, 0.38, 0.376, 0> color rgbt <0.839, 0.722, 0.722, 0>]
        [0.325, 0.711 color rgbt <0.839, 0.722, 0.722, 0> color rgbt <0.784, 0.627, 0.522, 0>]
        [0.711, 0.798 color rgbt <0.784, 0.627, 0.522, 0> color rgbt <0.769, 0.38, 0.376, 0>]
        [0.798, 0.895 color rgbt <0.769, 0.38, 0.376, 0> color rgbt <0.824, 0.557, 0.376, 0>]
        [0.895, 0.982 color rgbt <0.824, 0.557, 0.376, 0> color rgbt <0.784, 0.627, 0.522, 0>]
        [0.982, 1.001 color rgbt <0.784, 0.627, 0.522, 0> color rgbt <0.784, 0.627, 0.522, 0>]
      }
    }
  }

  // Granite layers with transparent parts (T_Grnt0a..24a), for stacking over others.
  #declare T_Grnt0a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.153 color rgbt <0.729, 0.502, 0.451, 0.306> color rgbt <0.769, 0.686, 0.592, 0.792>]
        [0.153, 0.398 color rgbt <0.769, 0.686, 0.592, 0.792> color rgbt <0.843, 0.753, 0.718, 0.396>]
        [0.398, 0.559 color rgbt <0.843, 0.753, 0.718, 0.396> color rgbt <0.78, 0.667, 0.561, 0.976>]
        [0.559, 0.729 color rgbt <0.78, 0.667, 0.561, 0.976> color rgbt <0.741, 0.659, 0.576, 0.82>]
        [0.729, 1.001 color rgbt <0.741, 0.659, 0.576, 0.82> color rgbt <0.729, 0.502, 0.451, 0.306>]
      }
    }
  }
  #declare T_Grnt1a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.212 color rgbt <0.898, 0.898, 0.851, 0.306> color rgbt <0.969, 0.98, 0.875, 0.792>]
        [0.212, 0.424 color rgbt <0.969, 0.98, 0.875, 0.792> color rgbt <0.859, 0.859, 0.859, 0.396>]
        [0.424, 0.627 color rgbt <0.859, 0.859, 0.859, 0.396> color rgbt <0.992, 0.922, 0.659, 0.976>]
        [0.627, 0.881 color rgbt <0.992, 0.922, 0.659, 0.976> color rgbt <0.937, 0.965, 0.902, 0.82>]
        [0.881, 1.001 color rgbt <0.937, 0.965, 0.902, 0.82> color rgbt <0.898, 0.898, 0.851, 0.306>]
      }
    }
  }
  #declare T_Grnt2a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.144 color rgbt <0.863, 0.757, 0.596, 0.596> color rgbt <0.925, 0.792, 0.714, 0.349>]
        [0.144, 0.288 color rgbt <0.925, 0.792, 0.714, 0.349> color rgbt <0.871, 0.702, 0.659, 0.784>]
        [0.288, 0.644 color rgbt <0.871, 0.702, 0.659, 0.784> color rgbt <0.992, 0.922, 0.659, 0.498>]
        [0.644, 0.983 color rgbt <0.992, 0.922, 0.659, 0.498> color rgbt <0.902, 0.812, 0.714, 0.722>]
        [0.983, 1.001 color rgbt <0.902, 0.812, 0.714, 0.722> color rgbt <0.863, 0.757, 0.596, 0.596>]
      }
    }
  }
  #declare T_Grnt3a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.153 color rgbt <0.831, 0.631, 0.569, 0.447> color rgbt <0.925, 0.831, 0.714, 0.678>]
        [0.153, 0.297 color rgbt <0.925, 0.831, 0.714, 0.678> color rgbt <0.871, 0.702, 0.659, 0.475>]
        [0.297, 0.441 color rgbt <0.871, 0.702, 0.659, 0.475> color rgbt <0.831, 0.631, 0.569, 0.918>]
        [0.441, 0.763 color rgbt <0.831, 0.631, 0.569, 0.918> color rgbt <0.937, 0.882, 0.82, 0.655>]
        [0.763, 1.001 color rgbt <0.937, 0.882, 0.82, 0.655> color rgbt <0.831, 0.631, 0.569, 0.447>]
      }
    }
  }
  #declare T_Grnt4a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.144 color rgbt <0.804, 0.569, 0.494, 0.569> color rgbt <0.816, 0.725, 0.537, 0.467>]
        [0.144, 0.449 color rgbt <0.816, 0.725, 0.537, 0.467> color rgbt <0.82, 0.58, 0.522, 0.584>]
        [0.449, 0.568 color rgbt <0.82, 0.58, 0.522, 0.584> color rgbt <0.882, 0.725, 0.537, 0.871>]
        [0.568, 0.754 color rgbt <0.882, 0.725, 0.537, 0.871> color rgbt <0.855, 0.729, 0.584, 0.816>]
        [0.754, 1.001 color rgbt <0.855, 0.729, 0.584, 0.816> color rgbt <0.804, 0.569, 0.494, 0.569>]
      }
    }
  }
  #declare T_Grnt5a = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.178 color rgbt <0.804, 0.569, 0.494, 0.569> color rgbt <0.855, 0.729, 0.584, 0.467>]
        [0.178, 0.356 color rgbt <0.855, 0.729, 0.584, 0.467> color rgbt <0.667, 0.502, 0.478, 0.584>]
        [0.356, 0.525 color rgbt <0.667, 0.502, 0.478, 0.584> color rgbt <0.859, 0.624, 0.545, 0.871>]
        [0.525, 0.729 color rgbt <0.859, 0.624, 0.545, 0.871> color rgbt <0.855, 0.729, 0.584, 0.816>]
        [0.729, 1.001 color rgbt <0.855, 0.729, 0.584, 0.816> color rgbt <0.804, 0.569, 0.494, 0.569>]
      }
    }
  }
  #declare T_Grnt6a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.263 color rgbt <0.545, 0.38, 0.345, 0.733> color rgbt <0.588, 0.475, 0.333, 0.741>]
        [0.263, 0.432 color rgbt <0.588, 0.475, 0.333, 0.741> color rgbt <0.675, 0.478, 0.404, 0.545>]
        [0.432, 0.551 color rgbt <0.675, 0.478, 0.404, 0.545> color rgbt <0.757, 0.635, 0.522, 0.384>]
        [0.551, 0.72 color rgbt <0.757, 0.635, 0.522, 0.384> color rgbt <0.659, 0.549, 0.443, 0.675>]
        [0.72, 1.001 color rgbt <0.659, 0.549, 0.443, 0.675> color rgbt <0.545, 0.38, 0.345, 0.733>]
      }
    }
  }
  #declare T_Grnt7a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.119 color rgbt <0.439, 0.31, 0.282, 0.631> color rgbt <0.463, 0.369, 0.259, 0.847>]
        [0.119, 0.322 color rgbt <0.463, 0.369, 0.259, 0.847> color rgbt <0.541, 0.369, 0.298, 0.549>]
        [0.322, 0.449 color rgbt <0.541, 0.369, 0.298, 0.549> color rgbt <0.573, 0.424, 0.286, 0.965>]
        [0.449, 0.729 color rgbt <0.573, 0.424, 0.286, 0.965> color rgbt <0.494, 0.396, 0.306, 0.741>]
        [0.729, 1.001 color rgbt <0.494, 0.396, 0.306, 0.741> color rgbt <0.439, 0.31, 0.282, 0.631>]
      }
    }
  }
  #declare T_Grnt8a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.119 color rgbt <0.31, 0.384, 0.42, 0.631> color rgbt <0.322, 0.369, 0.416, 0.847>]
        [0.119, 0.322 color rgbt <0.322, 0.369, 0.416, 0.847> color rgbt <0.424, 0.369, 0.42, 0.549>]
        [0.322, 0.449 color rgbt <0.424, 0.369, 0.42, 0.549> color rgbt <0.373, 0.424, 0.518, 0.965>]
        [0.449, 0.729 color rgbt <0.373, 0.424, 0.518, 0.965> color rgbt <0.482, 0.573, 0.533, 0.741>]
        [0.729, 1.001 color rgbt <0.482, 0.573, 0.533, 0.741> color rgbt <0.31, 0.384, 0.42, 0.631>]
      }
    }
  }
  #declare T_Grnt9a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.216 color rgbt <0.812, 0.812, 0.812, 0.835> color rgbt <0.745, 0.843, 0.835, 0.847>]
        [0.216, 0.241 color rgbt <0.745, 0.843, 0.835, 0.847> color rgbt <0.404, 0.337, 0.337, 0.463>]
        [0.241, 0.267 color rgbt <0.404, 0.337, 0.337, 0.463> color rgbt <0.773, 0.729, 0.745, 0.622>]
        [0.267, 0.759 color rgbt <0.773, 0.729, 0.745, 0.622> color rgbt <0.914, 0.843, 0.725, 0.651>]
        [0.759, 0.784 color rgbt <0.914, 0.843, 0.725, 0.651> color rgbt <0.153, 0.133, 0.208, 0.437>]
        [0.784, 0.81 color rgbt <0.153, 0.133, 0.208, 0.437> color rgbt <0.812, 0.812, 0.812, 0.835>]
        [0.81, 1.001 color rgbt <0.812, 0.812, 0.812, 0.835> color rgbt <0.812, 0.812, 0.812, 0.835>]
      }
    }
  }
  #declare T_Grnt10a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.179 color rgbt <0.843, 0.655, 0.655, 0.455> color rgbt <0.886, 0.769, 0.627, 0.608>]
        [0.179, 0.368 color rgbt <0.886, 0.769, 0.627, 0.608> color rgbt <0.906, 0.82, 0.714, 0.392>]
        [0.368, 0.538 color rgbt <0.906, 0.82, 0.714, 0.392> color rgbt <0.851, 0.671, 0.671, 0.659>]
        [0.538, 0.744 color rgbt <0.851, 0.671, 0.671, 0.659> color rgbt <0.89, 0.792, 0.675, 0.392>]
        [0.744, 0.983 color rgbt <0.89, 0.792, 0.675, 0.392> color rgbt <0.827, 0.612, 0.612, 0.706>]
        [0.983, 1.001 color rgbt <0.827, 0.612, 0.612, 0.706> color rgbt <0.843, 0.655, 0.655, 0.455>]
      }
    }
  }
  #declare T_Grnt11a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.894, 0.886, 0.886, 0.659> color rgbt <0.745, 0.745, 0.753, 0.584>]
        [0.154, 0.308 color rgbt <0.745, 0.745, 0.753, 0.584> color rgbt <0.902, 0.902, 0.859, 0.78>]
        [0.308, 0.444 color rgbt <0.902, 0.902, 0.859, 0.78> color rgbt <0.729, 0.706, 0.694, 0.686>]
        [0.444, 0.615 color rgbt <0.729, 0.706, 0.694, 0.686> color rgbt <0.588, 0.592, 0.635, 0.424>]
        [0.615, 0.803 color rgbt <0.588, 0.592, 0.635, 0.424> color rgbt <0.608, 0.616, 0.659, 0.761>]
        [0.803, 1.001 color rgbt <0.608, 0.616, 0.659, 0.761> color rgbt <0.894, 0.886, 0.886, 0.659>]
      }
    }
  }
  #declare T_Grnt12a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.89, 0.69, 0.69, 0.659> color rgbt <0.996, 0.835, 0.737, 0.659>]
        [0.154, 0.308 color rgbt <0.996, 0.835, 0.737, 0.659> color rgbt <0.745, 0.635, 0.651, 0.78>]
        [0.308, 0.444 color rgbt <0.745, 0.635, 0.651, 0.78> color rgbt <0.733, 0.596, 0.557, 0.686>]
        [0.444, 0.615 color rgbt <0.733, 0.596, 0.557, 0.686> color rgbt <0.996, 0.835, 0.737, 0.659>]
        [0.615, 0.803 color rgbt <0.996, 0.835, 0.737, 0.659> color rgbt <0.765, 0.616, 0.659, 0.761>]
        [0.803, 1.001 color rgbt <0.765, 0.616, 0.659, 0.761> color rgbt <0.89, 0.69, 0.69, 0.659>]
      }
    }
  }
  #declare T_Grnt13a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.8, 0.651, 0.557, 0> color rgbt <0.996, 0.835, 0.737, 0.608>]
        [0.154, 0.308 color rgbt <0.996, 0.835, 0.737, 0.608> color rgbt <0.8, 0.651, 0.557, 0.635>]
        [0.308, 0.444 color rgbt <0.8, 0.651, 0.557, 0.635> color rgbt <0.694, 0.624, 0.604, 0.294>]
        [0.444, 0.615 color rgbt <0.694, 0.624, 0.604, 0.294> color rgbt <0.8, 0.651, 0.557, 0.816>]
        [0.615, 0.812 color rgbt <0.8, 0.651, 0.557, 0.816> color rgbt <0.725, 0.655, 0.651, 0.957>]
        [0.812, 1.001 color rgbt <0.725, 0.655, 0.651, 0.957> color rgbt <0.8, 0.651, 0.557, 0>]
      }
    }
  }
  #declare T_Grnt14a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.996, 0.969, 0.8, 0.373> color rgbt <0.996, 0.682, 0.604, 0.412>]
        [0.154, 0.308 color rgbt <0.996, 0.682, 0.604, 0.412> color rgbt <0.906, 0.82, 0.714, 0.616>]
        [0.308, 0.444 color rgbt <0.906, 0.82, 0.714, 0.616> color rgbt <0.816, 0.631, 0.537, 0.443>]
        [0.444, 0.615 color rgbt <0.816, 0.631, 0.537, 0.443> color rgbt <0.89, 0.792, 0.675, 0.745>]
        [0.615, 0.812 color rgbt <0.89, 0.792, 0.675, 0.745> color rgbt <0.973, 0.627, 0.627, 0.6>]
        [0.812, 1.001 color rgbt <0.973, 0.627, 0.627, 0.6> color rgbt <0.996, 0.969, 0.8, 0.373>]
      }
    }
  }
  #declare T_Grnt15a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.154 color rgbt <0.996, 0.824, 0.78, 0.412> color rgbt <0.996, 0.698, 0.624, 0.412>]
        [0.154, 0.308 color rgbt <0.996, 0.698, 0.624, 0.412> color rgbt <0.906, 0.675, 0.553, 0.616>]
        [0.308, 0.444 color rgbt <0.906, 0.675, 0.553, 0.616> color rgbt <0.996, 0.682, 0.604, 0.412>]
        [0.444, 0.615 color rgbt <0.996, 0.682, 0.604, 0.412> color rgbt <0.996, 0.824, 0.78, 0.412>]
        [0.615, 0.812 color rgbt <0.996, 0.824, 0.78, 0.412> color rgbt <0.973, 0.627, 0.627, 0.6>]
        [0.812, 1.001 color rgbt <0.973, 0.627, 0.627, 0.6> color rgbt <0.996, 0.824, 0.78, 0.412>]
      }
    }
  }
  #declare T_Grnt16a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.078 color rgbt <0.769, 0.722, 0.69, 0.18> color rgbt <0.745, 0.69, 0.655, 1>]
        [0.078, 0.96 color rgbt <0.745, 0.69, 0.655, 1> color rgbt <0.839, 0.804, 0.78, 1>]
        [0.96, 1.001 color rgbt <0.839, 0.804, 0.78, 0.278> color rgbt <0.769, 0.722, 0.69, 0.18>]
      }
    }
  }
  #declare T_Grnt17a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.034 color rgbt <0.027, 0.012, 0.012, 0> color rgbt <0.851, 0.812, 0.741, 0.235>]
        [0.034, 0.342 color rgbt <0.851, 0.812, 0.741, 0.235> color rgbt <0.792, 0.694, 0.69, 0.839>]
        [0.342, 0.462 color rgbt <0.792, 0.694, 0.69, 0.839> color rgbt <0.631, 0.506, 0.471, 0.608>]
        [0.462, 0.632 color rgbt <0.631, 0.506, 0.471, 0.608> color rgbt <0.851, 0.812, 0.741, 0.922>]
        [0.632, 0.983 color rgbt <0.851, 0.812, 0.741, 0.922> color rgbt <0.647, 0.655, 0.655, 0.282>]
        [0.983, 1.001 color rgbt <0.647, 0.655, 0.655, 0.282> color rgbt <0.027, 0.012, 0.012, 0>]
      }
    }
  }
  #declare T_Grnt18a = texture {
    pigment {
      granite
      turbulence 0.6
      color_map {
        [0, 0.128 color rgbt <0.82, 0.58, 0.58, 0> color rgbt <0.851, 0.812, 0.741, 0.235>]
        [0.128, 0.282 color rgbt <0.851, 0.812, 0.741, 0.235> color rgbt <0.792, 0.694, 0.69, 0.282>]
        [0.282, 0.393 color rgbt <0.792, 0.694, 0.69, 0.282> color rgbt <0.647, 0.655, 0.655, 0.133>]
        [0.393, 0.59 color rgbt <0.647, 0.655, 0.655, 0.133> color rgbt <0.851, 0.812, 0.741, 0.333>]
        [0.59, 0.983 color rgbt <0.851, 0.812, 0.741, 0.333> color rgbt <0.647, 0.655, 0.655, 0.282>]
        [0.983, 1.001 color rgbt <0.647, 0.655, 0.655, 0.282> color rgbt <0.82, 0.58, 0.58, 0>]
      }
    }
  }
  #declare T_Grnt19a = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.3 color White transmit 0 color DimGray transmit 0.5]
        [0.3, 0.4 color DimGray transmit 0.5 color DimGray transmit 0.8]
        [0.4, 1 color DimGray transmit 0.8 color DimGray transmit 0.9]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt20a = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.2 color White transmit 0 color White transmit 0.7]
        [0.2, 0.3 color White transmit 0.7 color Clear]
        [0.3, 1 color Clear color Clear]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt21a = texture {
    pigment {
      granite
      turbulence 0
      color_map {
        [0, 0.2 color White transmit 0.4 color White transmit 0.8]
        [0.2, 0.3 color White transmit 0.8 color Clear]
        [0.3, 1 color Clear color Clear]
      }
    }
    finish { crand 0.02 }
  }
  #declare T_Grnt22a = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.175 color rgbt <1, 0.718, 0.541, 0.89> color rgbt <0.843, 0.678, 0.655, 0.753>]
        [0.175, 0.228 color rgbt <0.843, 0.678, 0.655, 0.753> color rgbt <0.906, 0.831, 0.773, 0.98>]
        [0.228, 0.386 color rgbt <0.906, 0.831, 0.773, 0.698> color rgbt <0.992, 0.718, 0.545, 0.794>]
        [0.386, 0.412 color rgbt <0.992, 0.718, 0.545, 0.794> color rgbt <0.333, 0.188, 0.067, 0.784>]
        [0.412, 0.439 color rgbt <0.333, 0.188, 0.067, 0.784> color rgbt <0.925, 0.557, 0.514, 0.778>]
        [0.439, 0.684 color rgbt <0.925, 0.557, 0.514, 0.678> color rgbt <0.984, 0.78, 0.655, 0.696>]
        [0.684, 0.781 color rgbt <0.984, 0.78, 0.655, 0.696> color rgbt <0.965, 0.847, 0.675, 0.88>]
        [0.781, 0.982 color rgbt <0.965, 0.847, 0.675, 0.88> color rgbt <1, 0.718, 0.541, 0.99>]
        [0.982, 1.001 color rgbt <1, 0.718, 0.541, 0.89> color rgbt <1, 0.718, 0.541, 0.89>]
      }
    }
  }
  #declare T_Grnt23a = texture {
    pigment {
      granite
      color_map {
        [0, 0.168 color rgbt <0.824, 0.725, 0.584, 0.6> color rgbt <0.514, 0.584, 0.533, 0.6>]
        [0.168, 0.301 color rgbt <0.514, 0.584, 0.533, 0.6> color rgbt <0.298, 0.376, 0.318, 0.6>]
        [0.301, 0.398 color rgbt <0.298, 0.376, 0.318, 0.6> color rgbt <0.263, 0.337, 0.282, 0.7>]
        [0.398, 0.558 color rgbt <0.263, 0.337, 0.282, 0.7> color rgbt <0.431, 0.506, 0.451, 0.6>]
        [0.558, 0.655 color rgbt <0.431, 0.506, 0.451, 0.6> color rgbt <0.529, 0.631, 0.471, 0.5>]
        [0.655, 0.735 color rgbt <0.529, 0.631, 0.471, 0.5> color rgbt <0.333, 0.376, 0.318, 0.7>]
        [0.735, 0.823 color rgbt <0.333, 0.376, 0.318, 0.7> color rgbt <0.298, 0.376, 0.318, 0.6>]
        [0.823, 0.876 color rgbt <0.298, 0.376, 0.318, 0.6> color rgbt <0.416, 0.376, 0.318, 0.5>]
        [0.876, 0.929 color rgbt <0.416, 0.376, 0.318, 0.5> color rgbt <0.416, 0.376, 0.318, 0.6>]
        [0.929, 1.001 color rgbt <0.416, 0.376, 0.318, 0.6> color rgbt <0.824, 0.725, 0.584, 0.7>]
      }
    }
  }
  #declare T_Grnt24a = texture {
    pigment {
      granite
      turbulence 0.5
      color_map {
        [0, 0.053 color rgbt <0.784, 0.627, 0.522, 0.5> color rgbt <0.784, 0.627, 0.624, 0.5>]
        [0.053, 0.263 color rgbt <0.784, 0.627, 0.624, 0.5> color rgbt <0.824, 0.557, 0.376, 0.5>]
        [0.263, 0.281 color rgbt <0.824, 0.557, 0.376, 0.5> color rgbt <0.643, 0.38, 0.376, 0.5>]
        [0.281, 0.325 color rgbt <0.643, 0.38, 0.376, 0.5> color rgbt <0.839, 0.722, 0.722, 0.5>]
        [0.325, 0.711 color rgbt <0.839, 0.722, 0.722, 0.5> color rgbt <0.784, 0.627, 0.522, 0.5>]
        [0.711, 0.798 color rgbt <0.784, 0.627, 0.522, 0.5> color rgbt <0.769, 0.38, 0.376, 0.5>]
        [0.798, 0.895 color rgbt <0.769, 0.38, 0.376, 0.5> color rgbt <0.824, 0.557, 0.376, 0.5>]
        [0.895, 0.982 color rgbt <0.824, 0.557, 0.376, 0.5> color rgbt <0.784, 0.627, 0.522, 0.5>]
        [0.982, 1.001 color rgbt <0.784, 0.627, 0.522, 0.5> color rgbt <0.784, 0.627, 0.522, 0.5>]
      }
    }
  }

  // Crack layers T_Crack1..4.
  #declare T_Crack1 = texture {
    pigment {
      marble
      turbulence 0.85
      color_map {
        [0, 0.04 color Black transmit 0.6 color Black transmit 1]
        [0.04, 0.97 color Scarlet transmit 0.8 color DimGray transmit 0.9]
        [0.97, 1.001 color Black transmit 0.9 color Black transmit 1]
      }
    }
  }
  #declare T_Crack2 = texture {
    pigment {
      granite
      turbulence 0.8
      color_map {
        [0, 0.5 color Clear color Clear]
        [0.5, 0.54 color Clear color Black]
        [0.54, 1 color Clear color Clear]
      }
    }
  }
  #declare T_Crack3 = texture {
    pigment {
      marble
      turbulence 0.85
      color_map {
        [0, 0.04 color Black transmit 0.6 color Black transmit 1]
        [0.04, 0.97 color DarkGreen transmit 0.8 color DarkGreen transmit 0.9]
        [0.97, 1.001 color Black transmit 0.9 color Black transmit 1]
      }
    }
  }
  #declare T_Crack4 = texture {
    pigment {
      marble
      turbulence 0.85
      color_map {
        [0, 0.03 color White transmit 0.3 color White transmit 1]
        [0.03, 0.97 color Black transmit 0.7 color DimGray transmit 0.9]
        [0.97, 1.001 color White transmit 0.9 color White transmit 1]
      }
    }
  }

  // Finished stone textures T_Stone1..24, built from the layers above.
  #declare T_Stone1 = texture {
    T_Grnt7
    scale <2, 3, 2>
    rotate <0, 0, 40>
  } texture { T_Grnt0a scale <2, 3, 2> rotate <0, 0, -30> finish { phong 1 phong_size 90 } }
  #declare T_Stone2 = texture {
    T_Grnt0
    scale <2, 3, 2>
    rotate <0, 0, 40>
  }
  texture { T_Grnt7a scale <1.3, 2, 1.3> rotate <0, 0, -30> rotate <40, 0, 0> finish { phong 1 phong_size 90 ambient 0.2 } }
  #declare T_Stone3 = texture {
    T_Grnt5
    scale <2, 3, 2>
    rotate <0, 0, 40>
  } texture { T_Grnt0a scale <2, 3, 2> rotate <0, 0, -30> finish { phong 1 phong_size 90 } }
  #declare T_Stone4 = texture {
    T_Grnt6
    scale <1.5, 3, 2>
    rotate <0, 0, 40>
    finish { diffuse 0.5 }
  } texture { T_Grnt10a scale <1, 3, 2> rotate <0, 0, -30> finish { phong 1 phong_size 90 } }
  #declare T_Stone5 = texture {
    T_Grnt12
    scale <2, 3, 2>
    rotate <0, 0, 40>
  }
  texture { T_Grnt17a scale <2, 3, 2> rotate <0, 0, -30> }
  texture { T_Crack1 scale <1, 2, 1.4> rotate <10, 0, -20> finish { phong 1 phong_size 90 ambient 0.2 } }
  #declare T_Stone6 = texture {
    T_Grnt18
    scale <1.5, 3, 3>
    rotate <0, 0, 40>
  }
  texture { T_Grnt19 scale <2, 4, 1.3> rotate <0, 0, 30> finish { phong 1 phong_size 90 } }
  texture { T_Crack1 scale <1, 2, 1.4> rotate <10, 0, -20> finish { phong 1 phong_size 90 ambient 0.2 } }
  #declare T_Stone7 = texture {
    pigment { color Salmon }
  }
  texture { T_Grnt6a scale <1, 3, 2> rotate <0, 0, 40> }
  texture { T_Grnt9a scale <3.5, 5, 4> rotate <0, 0, 60> finish { phong 1 phong_size 90 } }
  #declare T_Stone8 = texture {
    pigment { color White }
    finish { ambient 0.4 crand 0.06 diffuse 0.7 }
  }
  texture { T_Grnt0a scale <2, 3, 2> rotate <0, 0, -30> }
  texture { T_Grnt9a scale <5, 3, 4> rotate <0, 0, 40> finish { phong 1 ambient 0.2 diffuse 0.5 phong_size 90 } }
  #declare T_Stone9 = texture {
    T_Grnt9
    scale <1.2, 2.4, 1.2>
    rotate <0, 0, -30>
    rotate <40, 0, 0>
  }
  texture { T_Crack1 scale <1, 2, 1.4> rotate <10, 0, -20> finish { phong 1 phong_size 90 ambient 0.2 } }
  #declare T_Stone10 = texture {
    pigment { color Black }
  }
  texture { T_Grnt17a scale <3, 6, 2> rotate <0, 0, 50> }
  texture { T_Grnt3a scale <1, 2, 1> rotate <0, 0, -50> finish { phong 1 phong_size 90 } }
  #declare T_Stone11 = texture {
    pigment { color Black }
  }
  texture { T_Grnt15a scale <1.2, 3, 1.5> rotate <70, 0, 30> finish { crand 0.03 } }
  texture { T_Grnt2a scale <3, 3, 4> rotate <0, 0, 40> }
  texture { T_Crack1 scale <1, 2, 1.4> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone12 = texture {
    T_Grnt23
    scale <1, 5, 1>
    rotate <0, 0, 50>
    finish { ambient 0.2 crand 0.03 }
  } texture { T_Grnt0a scale <1, 3, 2> rotate <0, 0, -30> finish { phong 1 phong_size 90 } }
  #declare T_Stone13 = texture {
    T_Grnt24
    scale <2, 5, 2>
    rotate <0, 0, 50>
    finish { ambient 0.2 crand 0.03 }
  } texture { T_Grnt8a scale <1, 3, 2> rotate <0, 0, -30> finish { phong 1 phong_size 90 } }
  #declare T_Stone14 = texture {
    T_Grnt6
    scale <2, 3, 2>
    rotate <0, 0, -30>
    finish { ambient 0.2 diffuse 0.9 crand 0.03 }
  } texture { T_Grnt19a scale <1, 3, 1> rotate <0, 0, 40> finish { phong 1 phong_size 90 } }
  #declare T_Stone15 = texture {
    T_Grnt20
    scale <1, 2, 2>
    rotate <0, 0, -30>
    finish { ambient 0.2 diffuse 0.9 crand 0.03 }
  } texture { T_Grnt8a scale <1, 2, 1> rotate <0, 0, 40> finish { phong 1 phong_size 90 } }
  #declare T_Stone16 = texture {
    T_Grnt18
    scale <1.3, 2, 2>
    rotate <0, 0, -30>
    finish { ambient 0.2 diffuse 0.9 crand 0.03 }
  }
  texture { T_Grnt19 scale <2, 4, 2> rotate <0, 0, -30> finish { ambient 0.2 diffuse 0.9 crand 0.03 } }
  texture { T_Grnt20a scale <1, 2, 1> rotate <0, 0, 40> finish { phong 1 phong_size 90 } }
  #declare T_Stone17 = texture {
    T_Grnt20
    scale <1, 2, 2>
    rotate <0, 0, -30>
    finish { ambient 0.2 diffuse 0.9 crand 0.03 }
  } texture { T_Crack3 scale <1, 2, 1.4> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone18 = texture {
    pigment { color SeaGreen }
    finish { ambient 0.3 diffuse 0.6 crand 0.03 }
  }
  texture { T_Grnt22 scale <1.5, 0.7, 0.5> rotate <0, 0, 40> }
  texture { T_Grnt20a scale <2.5, 2, 0.5> rotate <0, 0, -50> }
  texture { T_Crack4 scale <0.7, 1, 1> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone19 = texture {
    T_Grnt26
    scale <1, 0.7, 0.5>
    rotate <0, 0, 40>
  } texture { T_Grnt20a scale <2, 3, 1> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone20 = texture {
    T_Grnt27
    scale <0.7, 0.99, 0.7>
    rotate <0, 0, 40>
  }
  texture { T_Grnt12a scale <1, 1.3, 2> rotate <0, 0, 40> }
  texture { T_Grnt20a scale <1.9, 3, 0.5> rotate <0, 0, -50> }
  texture { T_Crack1 scale <1, 0.6, 1> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone21 = texture {
    T_Grnt28
    scale <1.3, 2.5, 1.7>
    rotate <0, 0, 40>
  }
  texture { T_Grnt22 scale <1, 2, 2> rotate <0, 0, 40> }
  texture { T_Crack4 scale <1, 0.6, 1> rotate <10, 0, -20> finish { phong 1 phong_size 90 } }
  #declare T_Stone22 = texture {
    pigment { color Feldspar }
  }
  texture { T_Grnt8a scale <1, 2, 2> rotate <0, 0, 40> }
  texture { T_Grnt22 scale <2, 4, 1.5> rotate <0, 0, -50> }
  texture { T_Crack4 scale <1, 1, 1> rotate <10, 0, -40> finish { phong 1 phong_size 90 } }
  #declare T_Stone23 = texture {
    T_Grnt29
    scale <1, 1, 2>
    rotate <40, 0, 0>
    rotate <0, 0, 30>
  }
  texture { T_Grnt24a scale <2, 1, 2> rotate <40, 0, 0> rotate <0, 0, 30> }
  texture { T_Crack1 scale <1, 2, 1.5> rotate <0, 0, 40> }
  texture { pigment { color Yellow transmit 0.9 } finish { phong 1 phong_size 90 } }
  #declare T_Stone24 = texture {
    T_Grnt25
    scale <1, 1, 2>
    rotate <0, 0, 50>
    rotate <20, 0, 30>
  }
  texture { T_Grnt23a scale <2, 1, 2> rotate <40, 0, 0> rotate <0, 0, -30> }
  texture { pigment { color Gray transmit 0.8 } finish { phong 1 phong_size 90 } }
  #version Stones1_Inc_Temp;
#end
