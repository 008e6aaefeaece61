#version 3.7;
#include "include_with_error.inc"
