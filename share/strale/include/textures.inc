// Strale's textures.inc: the same identifiers and values as POV-Ray 3.7's textures.inc.
// Stone, sky, wood, metal and glass textures and patterns; the tiling pattern macros at the end.
#ifndef (Textures_Inc_Temp)
  #declare Textures_Inc_Temp = version;
  #version 3.5;
  #include "finish.inc"
  #ifdef (View_POV_Include_Stack)
    #debug "including textures.inc\n"
  #end

  // Stones: marbles, agates and granites (colour maps, then the pigments that use them).
  #declare Jade_Map = color_map {
    [0 rgb <0.1, 0.6, 0.1>]
    [0.8 rgb <0, 0.3, 0>]
    [0.8 rgb <0.1, 0.6, 0.1>]
    [1 rgb <0, 0.2, 0>]
  }
  #declare Jade = pigment { marble turbulence 1.8 color_map { Jade_Map } }
  #declare Red_Marble_Map =
    color_map { [0 rgb <0.8, 0.8, 0.6>] [0.8 rgb <0.8, 0.4, 0.4>] [1 rgb <0.8, 0.2, 0.2>] }
  #declare Red_Marble = pigment { marble color_map { Red_Marble_Map } turbulence 1 }
  #declare White_Marble_Map =
    color_map { [0 rgb <0.9, 0.9, 0.9>] [0.8 rgb <0.5, 0.5, 0.5>] [1 rgb <0.2, 0.2, 0.2>] }
  #declare White_Marble = pigment { marble turbulence 1 color_map { White_Marble_Map } }
  #declare Blood_Marble_Map =
    color_map { [0 color 0] [0.8 color rgb <0, 0.6, 0.6>] [0.9 color rgb <0.6, 0, 0>] [1 color 0] }
  #declare Blood_Marble = pigment { marble color_map { Blood_Marble_Map } turbulence 2.3 }
  #declare Blue_Agate_Map = color_map {
    [0.5 rgb <0.3, 0.3, 0.5>]
    [0.55 rgb <0.2, 0.2, 0.3>]
    [0.6 rgb <0.25, 0.25, 0.35>]
    [0.7 rgb <0.15, 0.15, 0.26>]
    [0.8 rgb <0.1, 0.1, 0.2>]
    [0.9 rgb <0.3, 0.3, 0.5>]
    [1 rgb <0.1, 0.1, 0.2>]
  }
  #declare Blue_Agate = pigment { agate color_map { Blue_Agate_Map } }
  #declare Sapphire_Agate_Map =
    color_map { [0 rgb <0, 0, 0.9>] [0.3 rgb <0, 0, 0.8>] [1 rgb <0, 0, 0.4>] }
  #declare Sapphire_Agate = pigment { agate color_map { Sapphire_Agate_Map } }
  #declare Brown_Agate_Map =
    color_map { [0 rgb 0] [0.5 rgb <0.9, 0.7, 0.6>] [0.6 rgb <0.9, 0.7, 0.4>] [1 rgb <0.7, 0.4, 0.2>] }
  #declare Brown_Agate = pigment { agate color_map { Brown_Agate_Map } }
  #declare Pink_Granite_Map = color_map {
    [0.4 rgb 0]
    [0.4 rgb <0.85, 0.85, 0.95>]
    [0.45 rgb <0.85, 0.85, 0.95>]
    [0.5 rgb <0.75, 0.75, 0.75>]
    [0.55 rgb <0.82, 0.57, 0.46>]
    [0.8 rgb <0.82, 0.57, 0.46>]
    [1 rgb <1, 0.5, 0>]
  }
  #declare Pink_Granite = pigment { granite color_map { Pink_Granite_Map } }

  // A layered stone texture.
  #declare PinkAlabaster = texture {
    pigment {
      bozo
      turbulence 0.25
      color_map { [0 rgb <0.9, 0.75, 0.75>] [1 rgb <0.6, 0.6, 0.6>] }
      scale 0.4
    }
    finish { ambient 0.25 }
  }
  texture { pigment { granite color_map { [0 rgbt <0.52, 0.39, 0.39, 1>] [0.9 rgbt <0.52, 0.39, 0.39, 0.5>] [0.9 rgbt <0.42, 0.14, 0.55, 0>] } scale 2 } finish { specular 1 roughness 0.0001 phong 0.25 phong_size 75 brilliance 4 } }

  // Skies and clouds.
  #declare Blue_Sky_Map = color_map { [0.5 rgb <0.25, 0.25, 0.5>] [0.6 rgb 0.7] [1 rgb 0.3] }
  #declare Blue_Sky = pigment { bozo color_map { Blue_Sky_Map } turbulence 0.3 }
  #declare Bright_Blue_Sky = pigment {
    bozo
    turbulence 0.56
    color_map { [0.5 rgb <0.5, 0.5, 1>] [0.6 rgb 1] [1 rgb 0.5] }
  }
  #declare Blue_Sky2 = pigment { agate color_map { [0.3 rgb <0, 0, 1>] [1 rgb 1] } scale 0.75 }
  #declare Blue_Sky3 = pigment {
    granite
    turbulence 0.1
    color_map { [0.3 rgb <0, 0, 1>] [1 rgb 1] }
    scale 0.75
  }
  #declare Blood_Sky = pigment {
    bozo
    turbulence 0.5
    color_map {
      [0 rgb <0.9, 0.7, 0>]
      [0.5 rgb <0.3, 0.2, 0>]
      [0.5 rgb <0.6, 0.025, 0>]
      [0.6 rgb <0.9, 0.7, 0>]
      [0.6 rgb <0.6, 0.025, 0>]
    }
  }
  #declare Apocalypse = pigment {
    bozo
    color_map { [0 rgb <0.8, 0, 0>] [0.4 rgb <0.4, 0, 0.4>] [0.6 rgb <0, 0, 0.2>] [1 rgb 0] }
  }
  #declare Clouds = pigment {
    bozo
    color_map { [0.1 rgbt <0.8, 0.8, 0.8, 0>] [0.5 rgbt <1, 1, 1, 1>] }
  }
  #declare FBM_Clouds = pigment {
    bozo
    turbulence 0.65
    octaves 6
    omega 0.7
    lambda 2
    color_map { [0 rgb 0.85] [0.1 rgb 0.75] [0.5 rgbt 1] }
    scale <6, 1, 6>
  }
  #declare Shadow_Clouds = texture {
    pigment { rgb <0.196078, 0.6, 0.8> }
    finish { ambient 0.7 diffuse 0 }
  }
  texture { pigment { FBM_Clouds } finish { ambient 1 diffuse 0 } }
  texture { pigment { FBM_Clouds translate -0.15 * y } finish { ambient 0.6 diffuse 0 } }

  // Woods: pigments, then the DMF and other layered wood textures.
  #declare Cherry_Wood = pigment {
    wood
    turbulence 0.3
    color_map { [0.8 rgb <0.66, 0.31, 0.2>] [0.8 rgb <0.4, 0.13, 0.06>] [1 rgb <0.2, 0.06, 0.03>] }
  }
  #declare Pine_Wood = pigment {
    wood
    turbulence 0.2
    color_map { [0.8 rgb <1, 0.72, 0.25>] [0.8 rgb <0.5, 0.5, 0.06>] [1 rgb <0.4, 0.4, 0.03>] }
  }
  #declare Dark_Wood = pigment {
    wood
    turbulence 0.2
    color_map { [0.8 rgb <0.43, 0.24, 0.05>] [0.8 rgb <0.4, 0.33, 0.06>] [1 rgb <0.2, 0.03, 0.03>] }
  }
  #declare Tan_Wood = pigment {
    wood
    turbulence 0.1
    color_map { [0.8 rgb <0.88, 0.6, 0.3>] [0.8 rgb <0.6, 0.4, 0.2>] [1 rgb <0.4, 0.3, 0.2>] }
  }
  #declare White_Wood = pigment {
    wood
    turbulence 0.6
    color_map {
      [0 rgb <0.93, 0.71, 0.53>]
      [0.8 rgb <0.98, 0.81, 0.6>]
      [0.8 rgb <0.6, 0.33, 0.27>]
      [1 rgb <0.7, 0.6, 0.23>]
    }
  }
  #declare Tom_Wood = pigment {
    wood
    turbulence 0.31
    color_map { [0.8 rgb <0.7, 0.3, 0>] [0.8 rgb <0.5, 0.2, 0>] [1 rgb <0.4, 0.1, 0>] }
  }
  #declare DMFWood1 = pigment {
    wood
    turbulence 0.04
    octaves 3
    scale <0.05, 0.05, 1>
    color_map { [0.1 rgb <0.6, 0.3, 0.18>] [0.9 rgb <0.3, 0.15, 0.09>] }
  }
  #declare DMFWood2 = pigment {
    wood
    turbulence 0.03
    octaves 4
    scale <0.05, 0.05, 1>
    color_map { [0.1 rgb <0.52, 0.37, 0.26>] [0.9 rgb <0.42, 0.26, 0.15>] }
  }
  #declare DMFWood3 = pigment {
    wood
    turbulence 0.05
    octaves 2
    scale <0.05, 0.05, 1>
    color_map { [0.1 rgb <0.4, 0.133, 0.066>] [0.9 rgb <0.2, 0.065, 0.033>] }
  }
  #declare DMFWood4 = pigment {
    wood
    turbulence 0.04
    octaves 3
    scale <0.05, 0.05, 1>
    color_map { [0.1 rgb <0.888, 0.6, 0.3>] [0.9 rgb <0.6, 0.4, 0.2>] }
  }
  #declare DMFWood5 = pigment {
    wood
    turbulence 0.05
    octaves 6
    scale <0.075, 0.075, 1>
    color_map { [0.1 rgb <0.3, 0.1, 0.05>] [0.9 rgb <0.25, 0.07, 0.038>] }
  }
  #declare DMFWood6 = texture {
    pigment {
      wood
      turbulence 0.04
      octaves 3
      scale <0.05, 0.05, 1>
      color_map { [0.1 rgb <0.88, 0.6, 0.4>] [0.9 rgb <0.6, 0.4, 0.3>] }
    }
    finish { specular 0.25 roughness 0.05 ambient 0.45 diffuse 0.33 reflection 0.15 }
  }
  texture { pigment { wood turbulence <0.1, 0.5, 1> octaves 5 lambda 3.25 scale <0.15, 0.5, 1> color_map { [0 rgbt <0.7, 0.6, 0.4, 0.1>] [0.1 rgbt <0.8, 0.6, 0.3, 0.5>] [0.1 rgbt <0.8, 0.6, 0.3, 0.65>] [0.9 rgbt <0.6, 0.4, 0.2, 0.975>] [1 rgbt <0.6, 0.4, 0.2, 1>] } rotate <5, 10, 5> translate -x * 2 } finish { specular 0.25 roughness 0.0005 ambient 0.1 diffuse 0.33 } }
  texture { pigment { rgbt <0.75, 0.15, 0, 0.95> } finish { specular 0.25 roughness 0.01 ambient 0 diffuse 0.33 } }
  #declare DMFLightOak = pigment {
    wood
    turbulence 0.05
    scale <0.2, 0.2, 1>
    color_map { [0.1 rgb <0.42, 0.26, 0.15>] [0.9 rgb <0.52, 0.37, 0.26>] }
  }
  #declare DMFDarkOak = pigment {
    wood
    turbulence 0.04
    octaves 3
    scale <0.2, 0.2, 1>
    color_map { [0.1 rgb <0.6, 0.3, 0.18>] [0.9 rgb <0.3, 0.15, 0.09>] }
  }
  #declare EMBWood1 = texture {
    pigment {
      wood
      turbulence 0.05
      color_map {
        [0 rgb <0.58, 0.45, 0.23>]
        [0.34 rgb <0.65, 0.45, 0.25>]
        [0.4 rgb <0.33, 0.23, 0.13>]
        [0.47 rgb <0.6, 0.4, 0.2>]
        [1 rgb <0.25, 0.15, 0.05>]
      }
    }
    finish { crand 0.02 ambient 0.32 diffuse 0.63 phong 0.2 phong_size 10 }
    normal { bumps 0.05 }
  }
  texture { pigment { bozo color_map { [0 rgbt <1, 1, 1, 1>] [0.8 rgbt <1, 0.9, 0.8, 0.8>] [1 rgbt <0.3, 0.2, 0.1, 0.4>] } scale 0.25 } }
  #declare Yellow_Pine = texture {
    pigment {
      wood
      turbulence 0.02
      color_map {
        [0.222 rgb <0.808, 0.671, 0.251>]
        [0.342 rgb <0.6, 0.349, 0.043>]
        [0.393 rgb <0.808, 0.671, 0.251>]
        [0.709 rgb <0.808, 0.671, 0.251>]
        [0.821 rgb <0.533, 0.298, 0.027>]
        [1 rgb <0.808, 0.671, 0.251>]
      }
      scale 0.1
      translate <10, 0, 0>
    }
  }
  texture { pigment { wood turbulence 0.01 color_map { [0 rgbt <1, 1, 1, 1>] [0.12 rgbt <0.702, 0.467, 0.118, 0.608>] [0.496 rgbt <1, 1, 1, 1>] [0.701 rgbt <1, 1, 1, 1>] [0.829 rgbt <0.702, 0.467, 0.118, 0.608>] [1 rgbt <1, 1, 1, 1>] } scale 0.5 translate <10, 0, 0> } }
  #declare Rosewood = texture {
    pigment {
      bozo
      turbulence 0.04
      color_map {
        [0 rgb <0.204, 0.11, 0.078>]
        [0.256 rgb <0.231, 0.125, 0.09>]
        [0.393 rgb <0.247, 0.133, 0.09>]
        [0.581 rgb <0.204, 0.11, 0.075>]
        [0.726 rgb <0.259, 0.122, 0.102>]
        [0.983 rgb <0.231, 0.125, 0.086>]
        [1 rgb <0.204, 0.11, 0.078>]
      }
      scale <0.5, 0.5, 1>
      translate <10, 0, 0>
    }
    finish { ambient 0.5 diffuse 0.8 }
  }
  texture { pigment { wood turbulence 0.04 color_map { [0 rgbt <0.545, 0.349, 0.247, 1>] [0.139 rgbt <0, 0, 0, 0.004>] [0.148 rgbt <0, 0, 0, 0.004>] [0.287 rgbt <0.545, 0.349, 0.247, 1>] [0.443 rgbt <0.545, 0.349, 0.247, 1>] [0.626 rgbt <0, 0, 0, 0.004>] [0.635 rgbt <0, 0, 0, 0.004>] [0.843 rgbt <0.545, 0.349, 0.247, 1>] } scale <0.5, 0.5, 1> translate <10, 0, 0> } finish { ambient 0.5 diffuse 0.8 } }
  #declare Sandalwood = texture {
    pigment {
      bozo
      turbulence 0.2
      color_map {
        [0 rgb <0.725, 0.659, 0.455>]
        [0.171 rgb <0.682, 0.549, 0.42>]
        [0.274 rgb <0.557, 0.451, 0.322>]
        [0.393 rgb <0.725, 0.659, 0.455>]
        [0.564 rgb <0.682, 0.549, 0.42>]
        [0.701 rgb <0.482, 0.392, 0.278>]
        [1 rgb <0.725, 0.659, 0.455>]
      }
      scale <0.2, 0.2, 1>
      scale 2
    }
  }
  texture { pigment { bozo turbulence 0.8 color_map { [0 rgbt <0.682, 0.604, 0.38, 1>] [0.087 rgbt <0.761, 0.694, 0.6, 0.02>] [0.226 rgbt <0.635, 0.553, 0.325, 1>] [0.348 rgbt <0.761, 0.694, 0.6, 0.02>] [0.496 rgbt <0.682, 0.604, 0.38, 1>] [0.565 rgbt <0.761, 0.694, 0.6, 0.02>] [0.661 rgbt <0.682, 0.604, 0.38, 1>] [0.835 rgbt <0.761, 0.694, 0.6, 0.02>] [1 rgbt <0.682, 0.604, 0.38, 1>] } scale 0.4 } }

  // Glasses: textures by name, each with its material M_* (texture and interior).
  #declare Glass_Finish = finish {
    specular 1
    roughness 0.001
    ambient 0
    diffuse 0
    reflection 0.1 #if (version <3.1)
    ior 1.5 #end
  }
  #declare Glass_Interior = interior { ior 1.5 }
  #declare Glass = texture { pigment { rgbf <1, 1, 1, 0.7> } finish { Glass_Finish } }
  #declare M_Glass = material { texture { Glass } interior { Glass_Interior } }
  #declare Glass2 = texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection 0.5 phong 0.3 phong_size 60 }
  }
  #declare M_Glass2 = material { texture { Glass2 } interior { Glass_Interior } }
  #declare Glass3 = texture {
    pigment { rgbf <0.98, 0.98, 0.98, 0.9> }
    finish {
      ambient 0.1
      diffuse 0.1
      reflection 0.1
      specular 0.8
      roughness 0.0003
      phong 1
      phong_size 400
    }
  }
  #declare M_Glass3 = material { texture { Glass3 } interior { Glass_Interior } }
  #declare Green_Glass = texture { Glass3 pigment { rgbf <0.8, 1, 0.95, 0.9> } }
  #declare M_Green_Glass = material { texture { Green_Glass } interior { Glass_Interior } }
  #declare NBglass = texture {
    pigment { rgbf <0.98, 1, 0.99, 0.75> }
    finish {
      ambient 0.1
      diffuse 0.1
      reflection 0.25
      specular 1
      roughness 0.001 #if (version <3.1)
      ior 1.5 #end
    }
  }
  #declare M_NB_Glass = material { texture { NBglass } interior { Glass_Interior } }
  #declare NBoldglass = texture { NBglass pigment { rgbf <0.8, 0.9, 0.85, 0.85> } }
  #declare M_NB_Old_Glass = material { texture { NBoldglass } interior { Glass_Interior } }
  #declare NBwinebottle = texture { NBglass pigment { rgbf <0.4, 0.72, 0.4, 0.6> } }
  #declare M_NB_Winebottle_Glass = material { texture { NBwinebottle } interior { Glass_Interior } }
  #declare NBbeerbottle = texture { NBglass pigment { rgbf <0.7, 0.5, 0.1, 0.6> } }
  #declare M_NB_Beerbottle_Glass = material { texture { NBbeerbottle } interior { Glass_Interior } }
  #declare Ruby_Glass = texture { NBglass pigment { rgbf <0.9, 0.1, 0.2, 0.8> } }
  #declare M_Ruby_Glass = material { texture { Ruby_Glass } interior { Glass_Interior } }
  #declare Dark_Green_Glass = texture { NBglass pigment { rgbf <0.1, 0.7, 0.8, 0.8> } }
  #declare M_Dark_Green_Glass =
    material { texture { Dark_Green_Glass } interior { Glass_Interior } }
  #declare Yellow_Glass = texture { NBglass pigment { rgbf <0.8, 0.8, 0.2, 0.8> } }
  #declare M_Yellow_Glass = material { texture { Yellow_Glass } interior { Glass_Interior } }
  #declare Orange_Glass = texture { NBglass pigment { rgbf <1, 0.5, 0, 0.8> } }
  #declare M_Orange_Glass = material { texture { Orange_Glass } interior { Glass_Interior } }
  #declare Vicks_Bottle_Glass = texture { NBglass pigment { rgbf <0.1, 0.15, 0.5, 0.9> } }
  #declare M_Vicks_Bottle_Glass =
    material { texture { Vicks_Bottle_Glass } interior { Glass_Interior } }

  // Metals: finishes, textures and the polished, brushed and rusty variants.
  #declare Metal =
    finish { metallic ambient 0.2 diffuse 0.7 brilliance 6 reflection 0.25 phong 0.75 phong_size 80 }
  #declare Chrome_Texture = texture {
    pigment { rgb <0.658824, 0.658824, 0.658824> }
    finish { ambient 0.3 diffuse 0.7 reflection 0.15 brilliance 8 specular 0.8 roughness 0.1 }
  }
  #declare Brass_Texture = texture { pigment { rgb <0.71, 0.65, 0.26> } finish { Metal } }
  #declare Gold_Texture = texture { pigment { rgb <0.85, 0.85, 0.1> } finish { Metal } }
  #declare Bronze_Texture = texture { pigment { rgb <0.55, 0.47, 0.14> } finish { Metal } }
  #declare Copper_Texture = texture { pigment { rgb <0.72, 0.45, 0.2> } finish { Metal } }
  #declare Silver_Texture = texture { pigment { rgb <0.9, 0.91, 0.98> } finish { Metal } }
  #declare Chrome_Metal = texture { Chrome_Texture }
  #declare Brass_Metal = texture { Brass_Texture }
  #declare Bronze_Metal = texture { Bronze_Texture }
  #declare Gold_Metal = texture { Gold_Texture }
  #declare Silver_Metal = texture { Silver_Texture }
  #declare Copper_Metal = texture { Copper_Texture }
  #declare Polished_Chrome = texture {
    pigment { rgb <0.2, 0.2, 0.2> }
    finish { ambient 0.1 diffuse 0.7 brilliance 6 reflection 0.6 phong 0.8 phong_size 120 }
  }
  #declare Polished_Brass = texture {
    pigment { rgb <0.578, 0.422, 0.195> }
    finish { metallic ambient 0.1 diffuse 0.8 brilliance 6 reflection 0.4 phong 0.8 phong_size 120 }
  }
  #declare New_Brass = texture {
    pigment { rgb <0.7, 0.56, 0.37> }
    finish { ambient 0.35 diffuse 1 brilliance 15 phong 0.41 phong_size 5 }
  }
  #declare Spun_Brass = texture { New_Brass normal { waves 0.35 frequency 2 scale 0.01 } }
  #declare Brushed_Aluminum =
    texture { Chrome_Metal normal { bumps - 0.5 scale <1, 0.001, 0.001> } }
  #declare SilverFinish =
    finish { metallic ambient 0.25 diffuse 0.65 reflection 0.45 brilliance 6 phong 1 phong_size 100 }
  #declare Silver1_Colour = color rgb <0.94, 0.93, 0.83>;
  #declare Silver2_Colour = color rgb <0.94, 0.93, 0.86>;
  #declare Silver3_Colour = color rgb <0.94, 0.93, 0.9>;
  #declare Silver1 = texture { pigment { Silver1_Colour } finish { SilverFinish } }
  #declare Silver2 = texture { pigment { Silver2_Colour } finish { SilverFinish } }
  #declare Silver3 = texture { pigment { Silver3_Colour } finish { SilverFinish } }
  #declare Brass_Valley = texture {
    pigment {
      granite
      color_map {
        [0.3 rgb <0.82, 0.57, 0.46>]
        [0.3 rgb <0, 0, 0>]
        [0.6 rgb <0.85, 0.85, 0.95>]
        [0.6 rgb <0.82, 0.57, 0.46>]
        [1 rgb <0.85, 0.85, 0.95>]
      }
    }
    finish { metallic brilliance 6 reflection 0.75 phong 0.75 }
  }
  #declare Rust = texture {
    pigment {
      granite
      color_map {
        [0 rgb <0.89, 0.51, 0.28>]
        [0.4 rgb <0.7, 0.13, 0>]
        [0.5 rgb <0.69, 0.41, 0.08>]
        [0.6 rgb <0.49, 0.31, 0.28>]
        [1 rgb <0.89, 0.51, 0.28>]
      }
    }
    finish { ambient 0.2 diffuse 0.4 }
  }
  #declare Rusty_Iron = texture {
    pigment {
      granite
      color_map {
        [0 rgb <0.42, 0.2, 0.2>]
        [0.5 rgb <0.5, 0.5, 0.02>]
        [0.6 rgb <0.6, 0.2, 0.2>]
        [0.6 rgb <0.3, 0.2, 0.2>]
      }
    }
    finish { ambient 0.2 diffuse 0.6 }
    normal { wrinkles 1 scale 0.1 }
  }
  #declare Soft_Silver = texture {
    pigment { Silver1_Colour }
    finish {
      metallic
      ambient 0.2
      diffuse 0.35
      specular 0.85
      roughness 0.01
      reflection 0.45
      brilliance 1.5
    }
  }
  #declare Metallic_Finish = finish {
    metallic
    ambient 0.1
    diffuse 0.65
    specular 0.85
    roughness 0.01
    reflection 0.45
    brilliance 1.5
  }
  #declare New_Penny = texture { pigment { rgb <0.6, 0.45, 0.4> } finish { Metallic_Finish } }
  #declare Tinny_Brass = texture { pigment { rgb <0.7, 0.56, 0.37> } finish { Metallic_Finish } }
  #declare Gold_Nugget = texture { pigment { rgb <0.5, 0.35, 0.25> } finish { Metallic_Finish } }
  #declare Aluminum = texture { pigment { rgb <0.55, 0.5, 0.45> } finish { Metallic_Finish } }
  #declare Bright_Bronze = texture { pigment { rgb <0.36, 0.28, 0.2> } finish { Metallic_Finish } }

  // Miscellaneous: stripes, gradients, water, cork, lightning and a star field.
  #declare Candy_Cane = pigment {
    gradient x + y
    color_map { [0.25 rgb <1, 0, 0>] [0.25 rgb <1, 1, 1>] [0.75 rgb <1, 1, 1>] [0.75 rgb <1, 0, 0>] }
  }
  #declare Peel = pigment {
    gradient x + y
    color_map {
      [0.25 rgbf <1, 0.5, 0, 0>]
      [0.25 rgbf <1, 1, 1, 1>]
      [0.75 rgbf <1, 1, 1, 1>]
      [0.75 rgbf <1, 0.5, 0, 0>]
    }
  }
  #declare Y_Gradient = pigment {
    gradient y
    color_map { [0 rgb <1, 0, 0>] [0.33 rgb <0, 0, 1>] [0.66 rgb <0, 1, 0>] [1 rgb <1, 0, 0>] }
  }
  #declare X_Gradient = pigment {
    gradient x
    color_map { [0 rgb <1, 0, 0>] [0.33 rgb <0, 0, 1>] [0.66 rgb <1, 1, 1>] }
  }
  #declare Water = texture {
    pigment { rgbf <0, 0, 1, 0.9> }
    normal { ripples 0.75 frequency 10 }
    finish { reflection { 0.3, 1 fresnel } conserve_energy }
  }
  #declare Water_Int = interior { ior 1.33 }
  #declare M_Water = material { texture { Water } interior { Water_Int } }
  #declare Cork = texture {
    pigment {
      granite
      color_map {
        [0 rgb <0.93, 0.71, 0.532>]
        [0.6 rgb <0.98, 0.81, 0.6>]
        [0.6 rgb <0.5, 0.3, 0.2>]
        [0.65 rgb <0.5, 0.3, 0.2>]
        [0.65 rgb <0.8, 0.53, 0.46>]
        [1 rgb <0.85, 0.75, 0.35>]
      }
    }
    finish { specular 0.1 roughness 0.5 }
    scale 0.25
  }
  #declare Lightning_CMap1 = color_map {
    [0 rgbf <1, 1, 1, 0>]
    [0.15 rgbf <0.94, 0.81, 0.99, 0.65>]
    [0.25 rgbf <0.94, 0.81, 0.99, 0.65>]
    [0.3 rgbf <0.87, 0.58, 0.98, 0.85>]
    [0.4 rgbf <0.87, 0.58, 0.98, 0.85>]
    [0.45 rgbf <0.73, 0.16, 0.96, 0.95>]
  }
  #declare Lightning1 = texture {
    pigment { marble color_map { Lightning_CMap1 } turbulence 0.5 }
    finish { ambient 1 }
  }
  #declare Lightning_CMap2 = color_map {
    [0 rgbf <1, 1, 1, 0>]
    [0.1 rgbf <0.94, 0.81, 0.99, 0.65>]
    [0.2 rgbf <0.94, 0.81, 0.99, 0.65>]
    [0.3 rgbf <0.87, 0.58, 0.98, 0.85>]
    [0.45 rgbf <0.87, 0.58, 0.98, 0.85>]
    [0.65 rgbf <0.73, 0.16, 0.96, 0.95>]
  }
  #declare Lightning2 = texture {
    pigment { granite color_map { Lightning_CMap2 } turbulence 0.5 }
    finish { ambient 1 }
  }
  #declare Starfield = texture {
    pigment {
      granite
      color_map {
        [0.72 rgb 0]
        [0.72 rgb 0.2]
        [0.75 rgb 0.4]
        [0.78 rgb 0.6]
        [0.81 rgb 0.8]
        [0.85 rgb 0.95]
        [0.91 rgb 1]
        [0.91 rgb 0]
      }
      scale 0.015
    }
    finish { ambient 1 }
  }
  // ---- Tiling pattern macros: each expands to a pattern usable in a pigment, normal or function.

  // Irregular_Bricks_Ptrn(Mortar, Length, Jitter, Roundness): a function pattern of bricks in rows
  // along x, each row shifted and its joints displaced by turbulence of strength Jitter.
  // Mortar is the joint width, Length the brick length (height 1), Roundness the corner power.
  #macro Irregular_Bricks_Ptrn(T, S, V, R)
    #local Bricks_Along = function {
      pattern {
        gradient x triangle_wave
        warp { turbulence V * x octaves 1 }
        warp { planar z 0 }
        warp { repeat z offset <0.5, 5, 0> }
        rotate -90 * x
      }
    }
    #local Bricks_Up = function { pattern { gradient y triangle_wave translate 0.5 * y } }
    function {
      pow(1 - min(1, pow(Bricks_Along(x / S, y, z) * (1 + T / S), 1 / R * 2)
                     + pow(Bricks_Up(x / S, y, z) * (1 + T), 1 / R * 2)), R / 2)
    }
  #end

  // Hex_Tiles_Ptrn(): hexagonal tiles in the x-z plane, 1 across the flats; the value is 0 on a
  // tile's centre line and 1 at its edges (a pigment_pattern, use it like any pattern).
  #macro Hex_Tiles_Ptrn()
    // a ramp across one edge region, turned six times around y
    #local Edge_Ramp = pigment { gradient x color_map { [0 rgb 1] [1 rgb 0] } scale sqrt(3) / 2 + 0.001 }
    #local One_Tile = pigment {
      radial
      pigment_map {
        #for (Side, 0, 5)
          [Side / 6 Edge_Ramp rotate (30 + 60 * Side) * y]
          [(Side + 1) / 6 Edge_Ramp rotate (30 + 60 * Side) * y]
        #end
      }
    }
    #local Half_Height = sqrt(3) / 2;
    pigment_pattern {
      radial
      pigment_map {
        [0 One_Tile translate <0.5, 0, -Half_Height>]
        [1 / 3 One_Tile translate <0.5, 0, -Half_Height>]
        [1 / 3 One_Tile translate <-1, 0, 0>]
        [2 / 3 One_Tile translate <-1, 0, 0>]
        [2 / 3 One_Tile translate <0.5, 0, Half_Height>]
        [1 One_Tile translate <0.5, 0, Half_Height>]
      }
      translate x
      warp { repeat 1.5 * x flip x }
      warp { repeat 0.5 * sqrt(3) * z flip z }
    }
  #end

  // Tiles_Ptrn(): square unit tiles in the x-y plane, 0 at each tile's edge rising to its centre.
  #macro Tiles_Ptrn()
    boxed scale 0.5 translate <0.5, 0.5, 0>
    warp { repeat x } warp { repeat y } warp { planar z, 0 }
  #end

  // Star_Ptrn(Radius, Points, Skip): a star of Points points in the x-y plane, value 1 inside;
  // Skip sets how sharp the points are (how many points a side passes, as in a drawn star).
  #macro Star_Ptrn(SR, NP, SP)
    #local Point_Width = 0.5 - SP / NP;
    #local Band = pigment {
      radial
      pigment_map {
        [0.5 - Point_Width / 2 rgb 0]
        [0.5 - Point_Width / 2 rgb 1]
        [0.5 + Point_Width / 2 rgb 1]
        [0.5 + Point_Width / 2 rgb 0]
      }
      translate SR * x
    }
    pigment_pattern {
      radial
      pigment_map {
        #for (Tip, 0, NP - 1)
          [(Tip + 0.5) / NP Band rotate Tip * 360 / NP * y]
          [(Tip + 0.5) / NP Band rotate (Tip + 1) * 360 / NP * y]
        #end
      }
      rotate -90 * x + 90 * z
    }
  #end
  #version Textures_Inc_Temp;
#end
