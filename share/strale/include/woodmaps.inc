// Strale's woodmaps.inc: the same identifiers and values as POV-Ray 3.7's woodmaps.inc.
// The colour maps M_Wood* that woods.inc and scenes use for wood grain.
#ifndef (Woodmaps_Inc_Temp)
  #declare Woodmaps_Inc_Temp = version;
  #version 3.5;
  #ifdef (View_POV_Include_Stack)
    #debug "including woodmaps.inc\n"
  #end
  #declare M_Wood1A = color_map {
    [0, 0.1 color rgb <0.88, 0.6, 0.4> color rgb <0.88, 0.6, 0.4>]
    [0.1, 0.9 color rgb <0.88, 0.6, 0.4> color rgb <0.6, 0.3, 0.2>]
    [0.9, 1 color rgb <0.6, 0.3, 0.2> color rgb <0.6, 0.3, 0.2>]
  }
  #declare M_Wood1B = color_map {
    [0, 0.1 color rgbt <0.55, 0.32, 0.2, 0.1> color rgbt <0.55, 0.32, 0.2, 0.5>]
    [0.1, 0.2 color rgbt <0.55, 0.35, 0.2, 0.65> color rgbt <0.88, 0.6, 0.4, 0.975>]
    [0.2, 0.3 color rgbt <0.88, 0.6, 0.4, 0.975> color rgbt <0.6, 0.3, 0.2, 1>]
    [0.3, 0.4 color rgbt <0.6, 0.3, 0.2, 0.1> color rgbt <0.6, 0.3, 0.2, 0.5>]
    [0.4, 0.9 color rgbt <0.6, 0.3, 0.2, 0.65> color rgbt <0.88, 0.6, 0.4, 0.975>]
    [0.9, 1 color rgbt <0.88, 0.6, 0.4, 0.975> color rgbt <0.55, 0.32, 0.2, 1>]
  }
  #declare M_Wood2A = color_map {
    [0, 0.1 color rgb <0.35, 0.16, 0.12> * 0.5 color rgb <0.35, 0.16, 0.12> * 0.5]
    [0.1, 0.9 color rgb <0.35, 0.2, 0.16> * 0.5 color rgb <0.46, 0.26, 0.18> * 0.5]
    [0.9, 1 color rgb <0.46, 0.26, 0.18> * 0.5 color rgb <0.35, 0.16, 0.12> * 0.5]
  }
  #declare M_Wood2B = color_map {
    [0, 0.1 color rgbt <0.5, 0.3, 0.2, 0.1> color rgbt <0.5, 0.3, 0.2, 0.5>]
    [0.1, 0.9 color rgbt <0.5, 0.3, 0.2, 0.65> color rgbt <0.5, 0.25, 0.15, 0.975>]
    [0.9, 1 color rgbt <0.5, 0.25, 0.15, 0.975> color rgbt <0.5, 0.3, 0.2, 0>]
  }
  #declare M_Wood3A = color_map {
    [0, 0.1 color rgb <0.75, 0.65, 0.45> color rgb <0.75, 0.65, 0.45>]
    [0.1, 0.9 color rgb <0.75, 0.65, 0.45> color rgb <0.7, 0.55, 0.4>]
    [0.9, 1 color rgb <0.7, 0.55, 0.4> color rgb <0.75, 0.65, 0.45>]
  }
  #declare M_Wood3B = color_map {
    [0, 0.1 color rgbt <0.7, 0.6, 0.4, 0.1> color rgbt <0.7, 0.6, 0.4, 0.5>]
    [0.1, 0.9 color rgbt <0.7, 0.6, 0.4, 0.65> color rgbt <0.75, 0.7, 0.6, 0.975>]
    [0.9, 1 color rgbt <0.75, 0.7, 0.6, 0.975> color rgbt <0.7, 0.6, 0.4, 1>]
  }
  #declare M_Wood4A = color_map {
    [0, 0.3 color rgb <0.3, 0.1, 0.15> color rgb <0.3, 0.15, 0.15>]
    [0.3, 0.6 color rgb <0.3, 0.15, 0.15> color rgb <0.5, 0.2, 0.15>]
    [0.6, 1 color rgb <0.5, 0.2, 0.15> color rgb <0.3, 0.1, 0.15>]
  }
  #declare M_Wood4B = color_map {
    [0, 0.3 color rgbt <0.32, 0.15, 0.17, 0> color rgbt <0.32, 0.13, 0.15, 0.2>]
    [0.3, 0.4 color rgbt <0.32, 0.13, 0.13, 0.35> color rgbt <0.52, 0.25, 0.23, 0.4>]
    [0.4, 0.6 color rgbt <0.52, 0.25, 0.23, 0.2> color rgbt <0.32, 0.13, 0.13, 0.35>]
    [0.6, 1 color rgbt <0.32, 0.13, 0.15, 0.5> color rgbt <0.32, 0.15, 0.2, 0>]
  }
  #declare M_Wood5A = color_map {
    [0, 0.3 color rgb <0.5, 0.35, 0.1> color rgb <0.5, 0.35, 0.1>]
    [0.3, 0.6 color rgb <0.5, 0.35, 0.1> color rgb <0.6, 0.45, 0.1>]
    [0.6, 1 color rgb <0.6, 0.45, 0.1> color rgb <0.5, 0.35, 0.1>]
  }
  #declare M_Wood5B = color_map {
    [0, 0.1 color rgbt <0.4, 0.35, 0.1, 1> color rgbt <0.4, 0, 0.1, 0.6>]
    [0.1, 0.9 color rgbt <0.4, 0, 0.1, 0.75> color rgbt <0.35, 0.4, 0.15, 0.9>]
    [0.9, 1 color rgbt <0.35, 0.4, 0.15, 0.9> color rgbt <0.4, 0.35, 0.1, 1>]
  }
  #declare M_Wood6A = color_map {
    [0, 0.3 color rgb <0.25, 0.1, 0.1> color rgb <0.25, 0.1, 0.1>]
    [0.3, 0.6 color rgb <0.25, 0.1, 0.1> color rgb <0.6, 0.15, 0.1>]
    [0.6, 1 color rgb <0.6, 0.15, 0.1> color rgb <0.25, 0.1, 0.1>]
  }
  #declare M_Wood6B = color_map {
    [0, 0.3 color rgbt <0.25, 0.1, 0.1, 0> color rgbt <0.25, 0.1, 0.1, 0.4>]
    [0.3, 0.5 color rgbt <0.25, 0.1, 0.1, 0.4> color rgbt <0.6, 0.15, 0.1, 1>]
    [0.5, 0.7 color rgbt <0.6, 0.15, 0.1, 1> color rgbt <0.25, 0.1, 0.1, 0.4>]
    [0.7, 1 color rgbt <0.6, 0.15, 0.1, 0.4> color rgbt <0.25, 0.1, 0.1, 0>]
  }
  #declare M_Wood7A = color_map {
    [0, 0.1 color rgb <0.6, 0.35, 0.2> color rgb <0.6, 0.35, 0.2>]
    [0.1, 0.9 color rgb <0.6, 0.35, 0.2> color rgb <0.9, 0.65, 0.3>]
    [0.9, 1 color rgb <0.9, 0.65, 0.3> color rgb <0.6, 0.35, 0.2>]
  }
  #declare M_Wood7B = color_map {
    [0, 0.1 color rgbt <0.9, 0.65, 0.3, 0> color rgbt <0.9, 0.65, 0.3, 0.3>]
    [0.1, 1 color rgbt <0.9, 0.65, 0.3, 0.3> color rgbt <1, 1, 1, 1>]
  }
  #declare M_Wood8A = color_map {
    [0, 0.1 color rgb <0.45, 0.3, 0.15> color rgb <0.45, 0.3, 0.15>]
    [0.1, 0.9 color rgb <0.55, 0.3, 0.15> color rgb <0.2, 0.15, 0.05>]
    [0.9, 1 color rgb <0.2, 0.15, 0.05> color rgb <0.45, 0.3, 0.15>]
  }
  #declare M_Wood8B = color_map {
    [0, 0.5 color rgbt <0.6, 0.35, 0.2, 0.3> color rgbt <0.6, 0.35, 0.2, 0.8>]
    [0.5, 1 color rgbt <0.6, 0.35, 0.2, 0.8> color rgbt <1, 1, 1, 1>]
  }
  #declare M_Wood9A = color_map {
    [0, 0.5 color rgb <1, 0.85, 0.5> color rgb <0.6, 0.4, 0.16>]
    [0.5, 0.7 color rgb <0.6, 0.4, 0.16> color rgb <0.6, 0.4, 0.16>]
    [0.7, 1 color rgb <0.6, 0.4, 0.16> color rgb <1, 0.85, 0.5>]
  }
  #declare M_Wood9B = color_map {
    [0, 0.5 color rgbt <1, 0.7, 0.25, 1> color rgbt <0.5, 0.3, 0.06, 0.4>]
    [0.5, 0.7 color rgbt <0.5, 0.3, 0.06, 0.4> color rgbt <0.5, 0.3, 0.06, 0.3>]
    [0.7, 1 color rgbt <0.5, 0.3, 0.06, 0.4> color rgbt <1, 0.7, 0.25, 1>]
  }
  #declare M_Wood10A = color_map {
    [0, 0.5 color rgb <1, 0.85, 0.5> color rgb <0.9, 0.7, 0.46>]
    [0.5, 0.7 color rgb <0.9, 0.7, 0.46> color rgb <0.9, 0.7, 0.46>]
    [0.7, 1 color rgb <0.9, 0.7, 0.46> color rgb <1, 0.85, 0.5>]
  }
  #declare M_Wood10B = color_map {
    [0, 0.5 color rgbt <1, 0.45, 0.1, 0.8> color rgbt <0.85, 0.65, 0.4, 0.4>]
    [0.5, 0.7 color rgbt <0.85, 0.65, 0.4, 0.4> color rgbt <0.85, 0.65, 0.4, 0.4>]
    [0.7, 1 color rgbt <0.85, 0.65, 0.4, 0.4> color rgbt <1, 0.45, 0.1, 0.8>]
  }
  #declare M_Wood11A = color_map {
    [0, 0.222 color rgb <0.8, 0.67, 0.25> color rgb <0.8, 0.67, 0.25>]
    [0.222, 0.342 color rgb <0.8, 0.67, 0.25> color rgb <0.6, 0.34, 0.04>]
    [0.342, 0.393 color rgb <0.6, 0.34, 0.04> color rgb <0.8, 0.67, 0.25>]
    [0.393, 0.709 color rgb <0.8, 0.67, 0.25> color rgb <0.8, 0.67, 0.25>]
    [0.709, 0.821 color rgb <0.8, 0.67, 0.25> color rgb <0.53, 0.29, 0.02>]
    [0.821, 1 color rgb <0.53, 0.29, 0.02> color rgb <0.8, 0.67, 0.25>]
  }
  #declare M_Wood11B = color_map {
    [0, 0.12 color rgbt <1, 1, 1, 1> color rgbt <0.7, 0.41, 0.11, 0.6>]
    [0.12, 0.231 color rgbt <0.7, 0.41, 0.11, 0.6> color rgbt <0.7, 0.46, 0.11, 0.6>]
    [0.231, 0.496 color rgbt <0.7, 0.46, 0.11, 0.6> color rgbt <1, 1, 1, 1>]
    [0.496, 0.701 color rgbt <1, 1, 1, 1> color rgbt <1, 1, 1, 1>]
    [0.701, 0.829 color rgbt <1, 1, 1, 1> color rgbt <0.7, 0.46, 0.11, 0.6>]
    [0.829, 1 color rgbt <0.7, 0.46, 0.11, 0.6> color rgbt <1, 1, 1, 1>]
  }
  #declare M_Wood12A = color_map {
    [0, 0.256 color rgb <0.2, 0.11, 0.07> * 1.25 color rgb <0.23, 0.12, 0.09> * 1.25]
    [0.256, 0.393 color rgb <0.23, 0.12, 0.09> * 1.25 color rgb <0.24, 0.13, 0.09> * 1.25]
    [0.393, 0.581 color rgb <0.24, 0.13, 0.09> * 1.25 color rgb <0.2, 0.11, 0.07> * 1.25]
    [0.581, 0.726 color rgb <0.2, 0.11, 0.07> * 1.25 color rgb <0.25, 0.12, 0.1> * 1.25]
    [0.726, 0.983 color rgb <0.25, 0.12, 0.1> * 1.25 color rgb <0.23, 0.12, 0.08> * 1.25]
    [0.983, 1 color rgb <0.23, 0.12, 0.08> * 1.25 color rgb <0.2, 0.11, 0.07> * 1.25]
  }
  #declare M_Wood12B = color_map {
    [0, 0.139 color rgbt <0.545, 0.349, 0.247, 1> color rgbt <0.45, 0.35, 0.32, 0.8>]
    [0.139, 0.148 color rgbt <0.45, 0.35, 0.32, 0.8> color rgbt <0.45, 0.35, 0.32, 0.8>]
    [0.148, 0.287 color rgbt <0.45, 0.35, 0.32, 0.8> color rgbt <0.545, 0.349, 0.247, 1>]
    [0.287, 0.443 color rgbt <0.545, 0.349, 0.247, 1> color rgbt <0.545, 0.349, 0.247, 1>]
    [0.443, 0.626 color rgbt <0.545, 0.349, 0.247, 1> color rgbt <0.45, 0.35, 0.32, 0.8>]
    [0.626, 0.635 color rgbt <0.45, 0.35, 0.32, 0.8> color rgbt <0.45, 0.35, 0.32, 0.8>]
    [0.635, 0.843 color rgbt <0.45, 0.35, 0.32, 0.8> color rgbt <0.545, 0.349, 0.247, 1>]
    [0.843, 1 color rgbt <0.545, 0.349, 0.247, 1> color rgbt <0.545, 0.349, 0.247, 1>]
  }
  #declare M_Wood13A = color_map {
    [0, 0.1 color rgb <0.6, 0.35, 0.2> color rgb <0.6, 0.35, 0.2>]
    [0.1, 0.9 color rgb <0.6, 0.35, 0.2> color rgb <0.9, 0.65, 0.3>]
    [0.9, 1 color rgb <0.9, 0.65, 0.3> color rgb <0.6, 0.35, 0.2>]
  }
  #declare M_Wood13B = color_map {
    [0, 0.4 color rgbt <1, 1, 1, 1> color rgbt <0.9, 0.65, 0.3, 0.3>]
    [0.4, 0.5 color rgbt <0.9, 0.65, 0.3, 0> color rgbt <0.9, 0.65, 0.3, 0.3>]
    [0.5, 1 color rgbt <0.9, 0.65, 0.3, 0.3> color rgbt <1, 1, 1, 1>]
  }
  #declare M_Wood14A = colour_map {
    [0 0.1 color rgb <0.8, 0.232, 0.115> color rgb <0.8, 0.232, 0.115>]
    [0.1 0.9 color rgb <0.8, 0.232, 0.115> color rgb <0.45, 0.115, 0.06>]
    [0.9 1 color rgb <0.45, 0.115, 0.06> color rgb <0.45, 0.115, 0.06>]
  }
  #declare M_Wood14B = colour_map {
    [0 0.1 color rgbt <0.7, 0.232, 0.115, 0.5> color rgbt <0.7, 0.232, 0.115, 0.7>]
    [0.1 0.15 color rgbt <0.7, 0.232, 0.115, 0.7> color rgbt <0.35, 0.115, 0.06, 0.9>]
    [0.15 0.2 color rgbt <0.7, 0.232, 0.115, 0.9> color rgbt <0.35, 0.115, 0.06, 0.7>]
    [0.2 1 color rgbt <0.35, 0.115, 0.06, 0.7> color rgbt <0.35, 0.115, 0.06, 0.5>]
  }
  #declare M_Wood15A = colour_map {
    [0 0.25 color rgb <0.504, 0.31, 0.078> * 0.7 color rgb <0.531, 0.325, 0.09> * 0.8]
    [0.25 0.4 color rgb <0.531, 0.325, 0.09> * 0.8 color rgb <0.547, 0.333, 0.09> * 0.5]
    [0.4 0.5 color rgb <0.547, 0.333, 0.09> * 0.5 color rgb <0.504, 0.31, 0.075> * 0.6]
    [0.5 0.7 color rgb <0.504, 0.31, 0.075> * 0.6 color rgb <0.559, 0.322, 0.102> * 0.4]
    [0.7 0.98 color rgb <0.559, 0.322, 0.102> * 0.4 color rgb <0.531, 0.325, 0.086> * 0.4]
    [0.98 1 color rgb <0.531, 0.325, 0.086> * 0.4 color rgb <0.504, 0.31, 0.078> * 0.7]
  }
  #declare M_Wood15B = colour_map {
    [0 0.25 color rgbt <0.404, 0.21, 0.078, 0.2> color rgbt <0.431, 0.225, 0.09, 0.8>]
    [0.25 0.4 color rgbt <0.431, 0.225, 0.09, 0.8> color rgbt <0.447, 0.233, 0.09, 0.2>]
    [0.4 0.5 color rgbt <0.447, 0.233, 0.09, 0.2> color rgbt <0.404, 0.21, 0.075, 0.6>]
    [0.5 0.7 color rgbt <0.404, 0.21, 0.075, 0.6> color rgbt <0.459, 0.222, 0.102, 0.2>]
    [0.7 0.98 color rgbt <0.459, 0.222, 0.102, 0.2> color rgbt <0.431, 0.225, 0.086, 0.4>]
    [0.98 1 color rgbt <0.431, 0.225, 0.086, 0.4> color rgbt <0.404, 0.21, 0.078, 0.1>]
  }
  #declare M_Wood16A = colour_map {
    [0 0.25 color rgb <0.504, 0.31, 0.078> * 0.7 color rgb <0.531, 0.325, 0.09> * 0.8]
    [0.25 0.4 color rgb <0.531, 0.325, 0.09> * 0.8 color rgb <0.547, 0.333, 0.09> * 0.5]
    [0.4 0.5 color rgb <0.547, 0.333, 0.09> * 0.5 color rgb <0.504, 0.31, 0.075> * 0.6]
    [0.5 0.7 color rgb <0.504, 0.31, 0.075> * 0.6 color rgb <0.559, 0.322, 0.102> * 0.4]
    [0.7 0.98 color rgb <0.559, 0.322, 0.102> * 0.4 color rgb <0.531, 0.325, 0.086> * 0.4]
    [0.98 1 color rgb <0.531, 0.325, 0.086> * 0.4 color rgb <0.504, 0.31, 0.078> * 0.7]
  }
  #declare M_Wood16B = colour_map {
    [0 0.25 color rgbt <0.404, 0.21, 0.078, 0.3> color rgbt <0.431, 0.225, 0.09, 0.6>]
    [0.25 0.4 color rgbt <0.431, 0.225, 0.09, 0.6> color rgbt <0.447, 0.233, 0.09, 0.3>]
    [0.4 0.5 color rgbt <0.447, 0.233, 0.09, 0.3> color rgbt <0.404, 0.21, 0.075, 0.4>]
    [0.5 0.7 color rgbt <0.404, 0.21, 0.075, 0.4> color rgbt <0.459, 0.222, 0.102, 0.2>]
    [0.7 0.98 color rgbt <0.459, 0.222, 0.102, 0.2> color rgbt <0.431, 0.225, 0.086, 0.5>]
    [0.98 1 color rgbt <0.431, 0.225, 0.086, 0.5> color rgbt <0.404, 0.21, 0.078, 0.3>]
  }
  #declare M_Wood17A = colour_map {
    [0 0.25 color rgb <0.7, 0.4, 0.15> * 0.9 color rgb <0.75, 0.42, 0.3> * 0.7]
    [0.25 0.4 color rgb <0.75, 0.42, 0.25> * 0.7 color rgb <0.74, 0.43, 0.3> * 0.5]
    [0.4 0.5 color rgb <0.74, 0.43, 0.2> * 0.5 color rgb <0.7, 0.42, 0.15> * 0.3]
    [0.5 0.7 color rgb <0.7, 0.42, 0.15> * 0.3 color rgb <0.64, 0.46, 0.1> * 0.4]
    [0.7 0.98 color rgb <0.64, 0.46, 0.1> * 0.4 color rgb <0.65, 0.42, 0.2> * 0.6]
    [0.98 1 color rgb <0.65, 0.42, 0.2> * 0.6 color rgb <0.6, 0.4, 0.15> * 0.9]
  }
  #declare M_Wood17B = colour_map {
    [0 0.25 color rgbt <0.4, 0.2, 0.08, 0.1> color rgbt <0.44, 0.23, 0.09, 0.2>]
    [0.25 0.4 color rgbt <0.44, 0.23, 0.09, 0.2> color rgbt <0.45, 0.25, 0.09, 0.3>]
    [0.4 0.5 color rgbt <0.45, 0.25, 0.09, 0.3> color rgbt <0.4, 0.2, 0.08, 0.6>]
    [0.5 0.7 color rgbt <0.4, 0.2, 0.08, 0.6> color rgbt <0.46, 0.23, 0.1, 0.3>]
    [0.7 0.98 color rgbt <0.46, 0.23, 0.1, 0.3> color rgbt <0.44, 0.23, 0.09, 0.2>]
    [0.98 1 color rgbt <0.44, 0.23, 0.09, 0.2> color rgbt <0.4, 0.2, 0.08, 0.1>]
  }
  #declare M_Wood18A = colour_map {
    [0 0.15 color rgb <1, 0.5, 0> color rgb <1, 0.5, 0> * 0.5]
    [0.15 0.25 color rgb <1, 0.5, 0> * 0.5 color rgb <1, 0.45, 0> * 0.7]
    [0.25 0.28 color rgb <1, 0.45, 0> * 0.8 color rgb <1, 0.36, 0> * 0.3]
    [0.28 0.4 color rgb <1, 0.36, 0> * 0.3 color rgb <1, 0.4, 0> * 0.4]
    [0.4 0.5 color rgb <1, 0.4, 0> * 0.4 color rgb <1, 0.4, 0> * 0.6]
    [0.5 0.7 color rgb <1, 0.5, 0> * 0.6 color rgb <1, 0.5, 0> * 0.7]
    [0.7 0.98 color rgb <1, 0.45, 0> * 0.7 color rgb <1, 0.45, 0> * 0.5]
    [0.98 1 color rgb <1, 0.45, 0> * 0.5 color rgb <1, 0.5, 0>]
  }
  #declare M_Wood18B = colour_map {
    [0 0.25 color rgbt <0.5, 0.26, 0.12, 0.3> color rgbt <0.54, 0.29, 0.13, 0.4>]
    [0.25 0.4 color rgbt <0.54, 0.29, 0.13, 0.4> color rgbt <0.55, 0.28, 0.1, 0.6>]
    [0.4 0.5 color rgbt <0.55, 0.28, 0.1, 0.6> color rgbt <0.5, 0.23, 0.15, 1>]
    [0.5 0.7 color rgbt <0.5, 0.23, 0.15, 1> color rgbt <0.56, 0.29, 0.17, 0.6>]
    [0.7 0.98 color rgbt <0.56, 0.29, 0.17, 0.6> color rgbt <0.54, 0.29, 0.13, 0.4>]
    [0.98 1 color rgbt <0.54, 0.29, 0.13, 0.4> color rgbt <0.5, 0.26, 0.12, 0.3>]
  }
  #declare M_Wood19A = color_map {
    [0 color rgb <0.5, 0.25, 0.125>]
    [0.4 color rgb <1, 0.5, 0.25>]
    [0.6 color rgb <1, 0.5, 0.25>]
    [1 color rgb <0.5, 0.25, 0.125>]
  }
  #declare M_Wood19B = color_map {
    [0 0.3 color rgb <0.35, 0.175, 0.0875> color rgb <1, 0.5, 0.25>]
    [0.3 1 color rgbf 1 color rgbf 1]
  }
  #version Woodmaps_Inc_Temp;
#end
