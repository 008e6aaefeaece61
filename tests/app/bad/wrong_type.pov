#version 3.7;
sphere { <0, 0, 0>, "one" pigment { rgb 1 } }
