#declare A = 1;
#include "inc_error.inc"
