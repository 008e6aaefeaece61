#version 3.7;
#declare X = 1 / ;
