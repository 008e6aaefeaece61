#version 3.7;
/* this comment never ends
sphere { 0, 1 }
