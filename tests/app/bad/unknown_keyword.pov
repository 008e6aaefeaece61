#version 3.7;
camera { location <0, 0, -5> look_at 0 }
spheer { <0, 0, 0>, 1 }
