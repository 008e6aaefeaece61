#version 3.7;
#debug "no closing quote
sphere { 0, 1 }
